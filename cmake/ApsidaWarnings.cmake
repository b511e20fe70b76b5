# Warnings, STRICT (-Werror) and sanitizers, applied per target with apsida_target_options().
add_library(apsida_options INTERFACE)
target_compile_options(apsida_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wold-style-cast
  -Wnon-virtual-dtor -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  $<$<BOOL:${APSIDA_STRICT}>:-Werror>)
if(APSIDA_SANITIZE)
  # GCC 12 warns falsely of maybe-uninitialized std::function state inside std::regex once the
  # sanitizers instrument it; the release build keeps that warning.
  target_compile_options(apsida_options INTERFACE -fsanitize=${APSIDA_SANITIZE}
                         -fno-omit-frame-pointer -fno-sanitize-recover=all
                         -Wno-maybe-uninitialized)
  target_link_options(apsida_options INTERFACE -fsanitize=${APSIDA_SANITIZE})
endif()

if(APSIDA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "APSIDA_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  # Every target instrumented for coverage and the sanitizers; only the fuzz targets link
  # libFuzzer's main.
  target_compile_options(apsida_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=all -g)
  target_link_options(apsida_options INTERFACE -fsanitize=address,undefined)
endif()

function(apsida_target_options target)
  target_link_libraries(${target} PRIVATE apsida_options)
endfunction()

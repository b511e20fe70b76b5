configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/Version.h @ONLY)
add_library(apsida_version INTERFACE)
target_include_directories(apsida_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_subdirectory(cli)
if(APSIDA_BUILD_VIEWS)
  add_subdirectory(desktop)
endif()

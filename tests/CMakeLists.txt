# One GoogleTest executable per layer; every test its own CTest entry with the layer's label.
# Long Monte Carlo runs carry the label `accuracy` and are left to `ctest -L accuracy`.
include(GoogleTest)

set(APSIDA_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(APSIDA_RESOURCES_DIR ${PROJECT_SOURCE_DIR}/resources)
# shared/ lies beside the repository (CI clones main next to a copy of it).
get_filename_component(APSIDA_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared ABSOLUTE)

function(apsida_add_gtest target label)
  gtest_discover_tests(${target}
    PROPERTIES LABELS ${label}
    DISCOVERY_TIMEOUT 60
    ${ARGN})
endfunction()

add_subdirectory(core)
add_subdirectory(accuracy)
add_subdirectory(geodesy)
add_subdirectory(io)
add_subdirectory(text)
add_subdirectory(cli)
add_subdirectory(run)
add_subdirectory(report)
if(APSIDA_BUILD_VIEWS)
  add_subdirectory(views)
  add_subdirectory(app)
endif()
if(APSIDA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The layering (tests/CheckLayering.cmake, docs/ARCHITECTURE.md): which layer may include which,
# which part of core which part, the third-party headers of each layer, at most 800 lines a file.
# QT_INCLUDE_DIR lets it tell a Qt class header's module (<QTableView> is QtWidgets).
set(layering_args -DROOT=${PROJECT_SOURCE_DIR})
get_target_property(qt_core_includes Qt6::Core INTERFACE_INCLUDE_DIRECTORIES)
foreach(dir ${qt_core_includes})
  if(dir MATCHES "^(.*)/QtCore$" AND IS_DIRECTORY "${dir}")
    list(APPEND layering_args -DQT_INCLUDE_DIR=${CMAKE_MATCH_1})
    break()
  endif()
endforeach()
add_test(NAME layering.check
         COMMAND ${CMAKE_COMMAND} ${layering_args} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayering.cmake)
# core|geodesy|io: the sanitizer preset runs it too.
set_tests_properties(layering.check PROPERTIES LABELS "core;geodesy;io;lint")
# … and the build itself fails on a violation, before any test runs.
add_custom_target(check_layering ALL
                  COMMAND ${CMAKE_COMMAND} ${layering_args}
                          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayering.cmake
                  COMMENT "Checking the layering (tests/CheckLayering.cmake)")
# The check itself fails: violations planted in a copy of the sources, one at a time.
add_test(NAME layering.check_fails_on_planted_violations
         COMMAND ${CMAKE_COMMAND} ${layering_args}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layering-planted
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayeringPlanted.cmake)
set_tests_properties(layering.check_fails_on_planted_violations PROPERTIES LABELS lint)
# No test-only library in a shipped program (configure time, and on the built binaries).
include(ShippedPrograms.cmake)

# Formatting: CI fails on unformatted code.
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
if(CLANG_FORMAT)
  add_test(NAME lint.clang_format
           COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DCLANG_FORMAT=${CLANG_FORMAT}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckFormat.cmake)
  set_tests_properties(lint.clang_format PROPERTIES LABELS lint)
endif()

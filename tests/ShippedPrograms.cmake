# No test-only library in a shipped program. The shipped programs are every executable, shared or
# module library the project defines outside tests/ (today apsida-cli and, with the views, apsida;
# a module such as a passport plugin counts as soon as it is added). Checked twice:
# * at configure time, on the link graph (LINK_LIBRARIES / INTERFACE_LINK_LIBRARIES, through every
#   target): configuring fails, naming the path to the library;
# * on the built binaries (CheckShippedPrograms.cmake: readelf's NEEDED entries and symbols), the
#   CTest entry layering.shipped_programs_link_no_test_library.
# Both run at the end of the top-level directory, when every target is known (in its scope: the
# functions below use no variable of tests/).

function(apsida_shipped_programs dir out)
  set(found "")
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type MATCHES "^(EXECUTABLE|SHARED_LIBRARY|MODULE_LIBRARY)$")
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    string(FIND "${sub}/" "${PROJECT_SOURCE_DIR}/tests/" at)
    if(NOT at EQUAL 0)
      apsida_shipped_programs("${sub}" more)
      list(APPEND found ${more})
    endif()
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# The test-only libraries a target links, directly or through others, each as "A → B → lib".
function(apsida_test_only_links target out)
  # A test-only library as CMake names it: imported target, plain name, -l flag or file.
  set(test_only
      "^(Qt[0-9]*::Test|GTest::.*|GMock::.*|benchmark::.*|-l(Qt6Test|gtest.*|gmock.*|benchmark.*)|(Qt6Test|gtest|gtest_main|gmock|gmock_main|benchmark|benchmark_main))$|(^|/)lib(Qt6Test|gtest|gtest_main|gmock|gmock_main|benchmark|benchmark_main)[.](a|so)")
  set(queue ${target})
  set(seen ${target})
  set(path.${target} ${target})
  set(found "")
  while(queue)
    list(POP_FRONT queue t)
    set(items "")
    get_target_property(imported ${t} IMPORTED)
    if(NOT imported)
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND items ${direct})
      endif()
    endif()
    get_target_property(interface ${t} INTERFACE_LINK_LIBRARIES)
    if(interface)
      list(APPEND items ${interface})
    endif()
    foreach(item ${items})
      # $<LINK_ONLY:x>, $<BUILD_INTERFACE:x>, …: the name inside; ::@(…) marks directories.
      string(REPLACE ">" "" item "${item}")
      string(REGEX REPLACE "^.*\\$<[A-Za-z_]*:" "" item "${item}")
      if(item STREQUAL "" OR item MATCHES "^::@")
        continue()
      endif()
      if(TARGET ${item})
        get_target_property(aliased ${item} ALIASED_TARGET)
        if(aliased)
          set(item ${aliased})
        endif()
      endif()
      if(item IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${item})
      set(path.${item} "${path.${t}} → ${item}")
      if(item MATCHES "${test_only}")
        list(APPEND found "${path.${item}}")
      elseif(TARGET ${item})
        list(APPEND queue ${item})
      endif()
    endforeach()
  endwhile()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

function(apsida_check_shipped_programs)
  set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/CheckShippedPrograms.cmake)
  apsida_shipped_programs("${PROJECT_SOURCE_DIR}" programs)
  set(files "")
  foreach(program ${programs})
    apsida_test_only_links(${program} links)
    foreach(link ${links})
      message(SEND_ERROR "${link}: a shipped program links no test-only library (Qt6::Test, "
                         "GoogleTest, GMock, Google Benchmark); tests/ShippedPrograms.cmake")
    endforeach()
    string(APPEND files "$<TARGET_FILE:${program}>|")
  endforeach()
  find_program(APSIDA_READELF NAMES readelf HINTS "${CMAKE_READELF}")
  if(NOT APSIDA_READELF)
    message(STATUS "readelf not found: the shipped programs' binaries are not inspected")
    return()
  endif()
  add_test(NAME layering.shipped_programs_link_no_test_library
           COMMAND ${CMAKE_COMMAND} -DREADELF=${APSIDA_READELF} "-DPROGRAMS=${files}" -P ${script})
  set_tests_properties(layering.shipped_programs_link_no_test_library PROPERTIES LABELS lint)
  # … and the inspection does see a test library: a test program must fail it.
  add_test(NAME layering.shipped_programs_check_sees_a_test_program
           COMMAND ${CMAKE_COMMAND} -DREADELF=${APSIDA_READELF}
                   "-DPROGRAMS=$<TARGET_FILE:apsida_geodesy_tests>" -P ${script})
  set_tests_properties(layering.shipped_programs_check_sees_a_test_program PROPERTIES
                       LABELS lint
                       PASS_REGULAR_EXPRESSION "apsida_geodesy_tests: holds GoogleTest/GMock code")
endfunction()

cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL apsida_check_shipped_programs)

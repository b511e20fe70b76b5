# Fails when a C++ file of the project is not formatted by .clang-format.
# Run as: cmake -DROOT=<source dir> -DCLANG_FORMAT=<program> -P CheckFormat.cmake
file(GLOB_RECURSE files ${ROOT}/core/*.h ${ROOT}/core/*.cpp ${ROOT}/io/*.h ${ROOT}/io/*.cpp
     ${ROOT}/geodesy/*.h ${ROOT}/geodesy/*.cpp ${ROOT}/text/*.h ${ROOT}/text/*.cpp
     ${ROOT}/report/*.h ${ROOT}/report/*.cpp
     ${ROOT}/views/*.h ${ROOT}/views/*.cpp ${ROOT}/run/*.h ${ROOT}/run/*.cpp ${ROOT}/app/*.h
     ${ROOT}/app/*.cpp
     ${ROOT}/tests/*.h ${ROOT}/tests/*.cpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${files}
                WORKING_DIRECTORY ${ROOT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "unformatted files (run clang-format -i):\n${err}")
endif()

# libFuzzer targets (clang only; -DAPSIDA_FUZZ=ON). See docs/FUZZING.md.
add_executable(apsida_las_fuzz LasFuzz.cpp)
target_link_libraries(apsida_las_fuzz PRIVATE apsida_io)
target_link_options(apsida_las_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
apsida_target_options(apsida_las_fuzz)

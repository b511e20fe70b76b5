# Google Benchmark programs; their numbers go into docs/PERFORMANCE.md (not run by ctest).
add_executable(apsida_bench
  StationBench.cpp
  ../core/SyntheticStation.cpp
)
target_include_directories(apsida_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(apsida_bench PRIVATE apsida_core benchmark::benchmark_main)
apsida_target_options(apsida_bench)

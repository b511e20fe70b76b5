# Google Benchmark programs; their numbers go into docs/PERFORMANCE.md (not run by ctest).
add_executable(apsida_bench
  StationBench.cpp
  LasReadBench.cpp
  SegmentBench.cpp
  ContinuousBench.cpp
  UncertaintyBench.cpp
  ../core/SyntheticStation.cpp
)
target_include_directories(apsida_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core)
target_link_libraries(apsida_bench PRIVATE apsida_core apsida_io benchmark::benchmark_main)
apsida_target_options(apsida_bench)

# Peak resident memory of reading a raw log (docs/PERFORMANCE.md).
add_executable(apsida_rss_probe RssProbe.cpp ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp)
target_link_libraries(apsida_rss_probe PRIVATE apsida_io apsida_core)
apsida_target_options(apsida_rss_probe)

# The desktop's first view and the raw log's pan / zoom frame times, on the real main window under
# an X server (docs/PERFORMANCE.md, "Desktop: first view and pan/zoom"; scripts/bench-desktop.sh).
if(TARGET apsida_desktop)
  add_executable(apsida_desktop_bench DesktopBench.cpp ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp)
  target_link_libraries(apsida_desktop_bench PRIVATE apsida_desktop)
  apsida_target_options(apsida_desktop_bench)
endif()

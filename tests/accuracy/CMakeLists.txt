# apsida_coverage: the coverage of the stated accuracy on simulated runs of a real tool
# (CoverageStudy.cpp). Short runs with fixed seeds in CI (label core); the long ones behind
# `ctest -L accuracy`; docs/ACCURACY.md gives the commands and their tables.
add_executable(apsida_coverage CoverageStudy.cpp)
target_link_libraries(apsida_coverage PRIVATE apsida_core)
apsida_target_options(apsida_coverage)

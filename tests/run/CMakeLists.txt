# apsida_run_tests: the run layer both front ends share (run/): its warnings, the passport's
# checksum. Label `run` (the sanitizer preset runs it too).
add_executable(apsida_run_tests
  RunWarningsTest.cpp
)
target_link_libraries(apsida_run_tests PRIVATE apsida_run GTest::gtest_main)
target_compile_definitions(apsida_run_tests PRIVATE
  APSIDA_TEST_DATA_DIR="${APSIDA_TEST_DATA_DIR}"
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}")
apsida_target_options(apsida_run_tests)
apsida_add_gtest(apsida_run_tests run)

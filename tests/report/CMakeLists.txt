# apsida_report_tests: the passport's parts (the accuracy statement's rows, the plots' geometry)
# without a display, and a passport written in-process on the offscreen platform. Label `report`
# (the CLI's passport: tests/cli/ReportTest).
add_executable(apsida_report_tests
  AccuracyStatementTest.cpp
  PassportAccuracyTest.cpp
  PlotAxesTest.cpp
  PlotMappingTest.cpp
)
target_link_libraries(apsida_report_tests PRIVATE apsida_report GTest::gtest_main)
target_compile_definitions(apsida_report_tests PRIVATE
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}")
apsida_target_options(apsida_report_tests)
apsida_add_gtest(apsida_report_tests report)

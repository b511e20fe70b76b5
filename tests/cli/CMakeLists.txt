# apsida_cli_tests: runs the real apsida-cli on files and checks its output and exit codes
# (shared/spec/cli.md). Label `cli`.
add_executable(apsida_cli_tests
  CliRunner.cpp
  PassportModuleTest.cpp
  ProjLoadTest.cpp
  AllanCommandTest.cpp
  BenchCommandTest.cpp
  BadInputTest.cpp
  ProcessBadInputTest.cpp
  ProcessCommandTest.cpp
  ProcessWarningsTest.cpp
  ProcessSummaryTest.cpp
  LanguageTest.cpp
  PassportLayoutTest.cpp
  SummaryCommandTest.cpp
  ReportTest.cpp
  SampleLogsTest.cpp
  TrajectoryCommandTest.cpp
  UncertaintyCommandTest.cpp
  OneAxisUncertaintyCommandTest.cpp
  PlanCommandTest.cpp
  VersionTest.cpp
)
target_include_directories(apsida_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(apsida_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(apsida_cli_tests PRIVATE
  APSIDA_CLI="$<TARGET_FILE:apsida-cli>"
  APSIDA_TEST_DATA_DIR="${APSIDA_TEST_DATA_DIR}"
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}"
  APSIDA_SHARED_DIR="${APSIDA_SHARED_DIR}"
  APSIDA_VERSION="${PROJECT_VERSION}")
add_dependencies(apsida_cli_tests apsida-cli)
apsida_target_options(apsida_cli_tests)
apsida_add_gtest(apsida_cli_tests cli)

# apsida_large_blocks_tests: the programs' operator new (app/LargeBlocks.cpp). Label `cli`.
add_executable(apsida_large_blocks_tests LargeBlocksTest.cpp ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp)
target_link_libraries(apsida_large_blocks_tests PRIVATE GTest::gtest_main)
apsida_target_options(apsida_large_blocks_tests)
apsida_add_gtest(apsida_large_blocks_tests cli)

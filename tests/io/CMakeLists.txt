# apsida_io_tests: the readers of io/ on strings, on the shipped sample and on the bad tables of
# tests/data/bench/. Label `io`.
add_executable(apsida_io_tests
  AtomicFileTest.cpp
  BenchTableReaderTest.cpp
  CsvFormatTest.cpp
  CsvTableTest.cpp
  InputFileTest.cpp
  ProcessedLasWriterTest.cpp
  ResultJsonTest.cpp
  ResultJsonReaderTest.cpp
  TruthTableTest.cpp
  SurveyCsvExportTest.cpp
  WitsmlTrajectoryWriterTest.cpp
  LasReaderTest.cpp
  LasStreamingTest.cpp
  MessageTextTest.cpp
  NumberParsingTest.cpp
  PlainDecimalTest.cpp
  ProjectFileTest.cpp
  RawLogBadInputTest.cpp
  RawLogReaderTest.cpp
  RawLogWriterTest.cpp
  RawLogWarningsTest.cpp
  Spe90408AppendixETest.cpp
  StaticRecordAnalysisTest.cpp
  TextTest.cpp
  ToolModelFileTest.cpp
  TrajectoryTableTest.cpp
)
target_link_libraries(apsida_io_tests PRIVATE apsida_io GTest::gtest_main)
# The export tests walk the WITSML tree and parse the result JSON back.
target_link_libraries(apsida_io_tests PRIVATE pugixml::pugixml nlohmann_json::nlohmann_json)
target_compile_definitions(apsida_io_tests PRIVATE
  APSIDA_TEST_DATA_DIR="${APSIDA_TEST_DATA_DIR}"
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}"
  APSIDA_SHARED_DIR="${APSIDA_SHARED_DIR}")
apsida_target_options(apsida_io_tests)
apsida_add_gtest(apsida_io_tests io)

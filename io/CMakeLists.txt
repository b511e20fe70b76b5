# apsida_io: files in and out: CSV and LAS tables, raw logs, project files (JSON), error models, and
# the exports of a run (survey CSV, processed LAS, WITSML 1.4.1.1, result JSON), each reader beside
# its writer (result.json: ResultJsonReader; the truth table: TruthTable). Plain C++: no Qt, no VTK.
add_library(apsida_io STATIC
  AtomicFileWriter.cpp
  BenchTableReader.cpp
  CsvFormat.cpp
  CsvTable.cpp
  AtomicFile.cpp
  StationTable.cpp
  FileBytes.cpp
  InputError.cpp
  MessageText.cpp
  Warning.cpp
  LasFile.cpp
  LasHeaderParser.cpp
  LasDataParser.cpp
  LasReader.cpp
  LasWriter.cpp
  NumberParsing.cpp
  ProjectFile.cpp
  ToolModelFile.cpp
  ProcessedLasWriter.cpp
  ResultJson.cpp
  ResultJsonReader.cpp
  RunDescription.cpp
  SurveyCsvExport.cpp
  WitsmlTrajectoryWriter.cpp
  RawLogReader.cpp
  RawLogWriter.cpp
  StaticRecordAnalysis.cpp
  Text.cpp
  TextEncoding.cpp
  TrajectoryTable.cpp
  TruthTable.cpp
)
add_library(apsida::io ALIAS apsida_io)
target_include_directories(apsida_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_io PUBLIC apsida_core PRIVATE FastFloat::fast_float nlohmann_json::nlohmann_json
                      Threads::Threads)
# The exports of a processed run (reports and exchange): WITSML through pugixml.
target_link_libraries(apsida_io PRIVATE pugixml::pugixml)
apsida_target_options(apsida_io)

# The built-in error models (resources/error-models) compiled into apsida_io.
set(APSIDA_EM_DIR ${PROJECT_SOURCE_DIR}/resources/error-models)
file(READ ${APSIDA_EM_DIR}/spe90408_example_models.csv APSIDA_EM_SPE)
file(READ ${APSIDA_EM_DIR}/GYRO-NS.json APSIDA_EM_GYRO_NS)
file(READ ${APSIDA_EM_DIR}/GYRO-NS-CT.json APSIDA_EM_GYRO_NS_CT)
file(READ ${APSIDA_EM_DIR}/GYRO-MWD.json APSIDA_EM_GYRO_MWD)
configure_file(ErrorModelData.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/io/ErrorModelData.h @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${APSIDA_EM_DIR}/spe90408_example_models.csv ${APSIDA_EM_DIR}/GYRO-NS.json
  ${APSIDA_EM_DIR}/GYRO-NS-CT.json ${APSIDA_EM_DIR}/GYRO-MWD.json)
target_sources(apsida_io PRIVATE ErrorModelReader.cpp)
target_include_directories(apsida_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# apsida_io: files in and out (CSV, LAS; later WITSML and project files). Plain C++: no Qt, no VTK.
add_library(apsida_io STATIC
  AtomicFileWriter.cpp
  BenchTableReader.cpp
  CsvFormat.cpp
  CsvTable.cpp
  AtomicFile.cpp
  StationTable.cpp
  FileBytes.cpp
  InputError.cpp
  LasFile.cpp
  LasReader.cpp
  LasWriter.cpp
  NumberParsing.cpp
  ProjectFile.cpp
  ProcessedLasWriter.cpp
  ResultJson.cpp
  SurveyCsvExport.cpp
  WitsmlTrajectoryWriter.cpp
  RawLogReader.cpp
  RawLogWriter.cpp
  Text.cpp
  TextEncoding.cpp
  TrajectoryTable.cpp
  TruthTable.cpp
)
add_library(apsida::io ALIAS apsida_io)
target_include_directories(apsida_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_io PUBLIC apsida_core PRIVATE FastFloat::fast_float nlohmann_json::nlohmann_json)
# The exports of a processed run (reports and exchange): WITSML through pugixml.
target_link_libraries(apsida_io PRIVATE pugixml::pugixml)
apsida_target_options(apsida_io)

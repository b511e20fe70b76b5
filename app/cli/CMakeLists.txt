add_executable(apsida-cli
  main.cpp
  AllanCommand.cpp
  BenchCommand.cpp
  PlanCommand.cpp
  ProcessCommand.cpp
  SimulateCommand.cpp
  SummaryCommand.cpp
  TrajectoryCommand.cpp
  UncertaintyCommand.cpp
  ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp
)
target_include_directories(apsida-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida-cli PRIVATE apsida_run apsida_text apsida_io apsida_geodesy apsida_core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
apsida_target_options(apsida-cli)
install(TARGETS apsida-cli RUNTIME DESTINATION bin)

# apsida-cli in two parts (issue 17: start-up). The command line itself is the module
# libapsida_cli.so (main.cpp and the commands, with Qt Core and our libraries); the program file
# apsida-cli (Launcher.cpp) links no Qt and none of our libraries, answers --version itself and
# loads the module for everything else, in the same process. The launcher keeps the program's
# replaceable operator new/delete (app/LargeBlocks.cpp): defined in the executable, they are the
# ones the module, Qt and libstdc++ all bind to, as when the CLI was one file.
add_library(apsida_cli MODULE
  main.cpp
  AllanCommand.cpp
  BenchCommand.cpp
  PlanCommand.cpp
  ProcessCommand.cpp
  SimulateCommand.cpp
  SummaryCommand.cpp
  TrajectoryCommand.cpp
  UncertaintyCommand.cpp
)
target_include_directories(apsida_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_cli PRIVATE apsida_run apsida_text apsida_io apsida_geodesy apsida_core CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# One exported symbol (apsida_cli_main).
apsida_program_module(apsida_cli)

add_executable(apsida-cli Launcher.cpp ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp)
target_include_directories(apsida-cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(apsida-cli PRIVATE
  APSIDA_CLI_MODULE_BUILD_PATH="$<TARGET_FILE:apsida_cli>")
add_dependencies(apsida-cli apsida_cli)
apsida_target_options(apsida-cli)
install(TARGETS apsida-cli RUNTIME DESTINATION bin)

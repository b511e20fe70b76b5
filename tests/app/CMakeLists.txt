# apsida_app_tests: the desktop window driven by QTest under Xvfb. Label `views` (GUI tests need a
# display; scripts/test.sh starts an Xvfb).
add_executable(apsida_app_tests
  ../views/ViewsTestMain.cpp
  AllanDialogTest.cpp
  DataSafetyTest.cpp
  ExportIdentityTest.cpp
  FirstViewTest.cpp
  HonestInteractionTest.cpp
  InteractionTest.cpp
  MainWindowTest.cpp
  PlanDialogTest.cpp
  PlanOverlayTest.cpp
  RunPanelsTest.cpp
  RussianStringsTest.cpp
  ScreenshotTest.cpp
  ToolModelSettingsTest.cpp
  WellDataTest.cpp
)
target_include_directories(apsida_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(apsida_app_tests PRIVATE apsida_desktop GTest::gtest Qt6::Test Qt6::PrintSupport)
target_compile_definitions(apsida_app_tests PRIVATE
  APSIDA_APP="$<TARGET_FILE:apsida>"
  APSIDA_CLI="$<TARGET_FILE:apsida-cli>"
  APSIDA_TEST_DATA_DIR="${APSIDA_TEST_DATA_DIR}"
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}"
  APSIDA_VIEW_IMAGES_DIR="${CMAKE_BINARY_DIR}/view-images")
add_dependencies(apsida_app_tests apsida apsida-cli)
apsida_target_options(apsida_app_tests)
apsida_add_gtest(apsida_app_tests views)

# apsida_views_tests: the views layer's link-time facts. Label `views`.
add_executable(apsida_views_tests
  ViewsTestMain.cpp
  DependencyInfoTest.cpp
  VtkWidgetTest.cpp
  ViewTestSupport.cpp
  TrajectoryViewTest.cpp
  WellPlotViewTest.cpp
  AzimuthErrorViewTest.cpp
  WhipstockViewTest.cpp
  RawLogViewTest.cpp
  UncertaintyGeometryTest.cpp
  AllanViewTest.cpp
  ReadableViewsTest.cpp
  TableCellsTest.cpp
)
target_link_libraries(apsida_views_tests PRIVATE apsida_views GTest::gtest Qt6::Test ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS apsida_views_tests MODULES ${VTK_LIBRARIES})
# The rendered views are kept here for review (not committed, no baselines yet).
target_compile_definitions(apsida_views_tests PRIVATE
  APSIDA_VIEW_IMAGES_DIR="${CMAKE_BINARY_DIR}/view-images")
apsida_target_options(apsida_views_tests)
apsida_add_gtest(apsida_views_tests views)

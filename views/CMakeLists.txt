# apsida_views: Qt6 widgets, VTK scenes, the station and continuous tables, the messages and the
# run summary (the well passport is
# apsida_report, report/). VTK stays inside views/*.cpp
# and is linked privately; never VTK::GUISupportQt (Debian builds it against Qt5).
add_library(apsida_views STATIC
  DependencyInfo.cpp
  StationTableModel.cpp
  ContinuousTableModel.cpp
  MessagesModel.cpp
  RunSummaryPanel.cpp
  SceneLabels.cpp
  VtkWidget.cpp
  ChartSupport.cpp
  TextStyle.cpp
  VtkView.cpp
  RunView.cpp
  WellPath.cpp
  UncertaintyGeometry.cpp
  PlannedPath.cpp
  TrajectoryScene.cpp
  TrajectoryView.cpp
  WellPlotScene.cpp
  WellPlotView.cpp
  PlanView.h
  SectionView.cpp
  AzimuthErrorScene.cpp
  AzimuthErrorView.cpp
  WhipstockScene.cpp
  WhipstockView.cpp
  RawLogScene.cpp
  RawLogView.cpp
  AllanScene.cpp
  AllanView.cpp
)
set_target_properties(apsida_views PROPERTIES AUTOMOC ON)
add_library(apsida::views ALIAS apsida_views)
target_include_directories(apsida_views PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_views
  PUBLIC apsida_text apsida_io apsida_geodesy apsida_core Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL
  PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS apsida_views MODULES ${VTK_LIBRARIES})
apsida_target_options(apsida_views)


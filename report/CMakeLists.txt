# apsida_report: the well passport (PDF). Qt Gui only (QPdfWriter, QPainter, QTextDocument): no
# widgets, no VTK, no display, so that apsida-cli writes it on the offscreen platform; built in
# every configuration (the sanitizer build of the CLI too).
add_library(apsida_report STATIC
  AccuracyStatement.cpp
  GuiEnvironment.cpp
  PassportReport.cpp
  PlotMapping.cpp
)
target_include_directories(apsida_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_report PUBLIC apsida_io apsida_core Qt6::Gui)
apsida_target_options(apsida_report)

# apsida_report: the well passport (PDF). Qt Gui only (QPdfWriter, QPainter, QTextDocument): no
# widgets, no VTK, no display. Built as a static library (its tests link it) and as the module
# libapsida_passport.so that run/PassportModule loads on demand, so that a program which writes
# no passport never maps Qt Gui; built in every configuration (the sanitizer build of the CLI too).
add_library(apsida_report STATIC
  AccuracyStatement.cpp
  GuiEnvironment.cpp
  PassportPlots.cpp
  PassportReport.cpp
  PassportWords.cpp
  PlanReport.cpp
  PlotAxes.cpp
  PlotMapping.cpp
)
target_include_directories(apsida_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_report PUBLIC apsida_text apsida_io apsida_core Qt6::Gui)
apsida_target_options(apsida_report)

# The module: one exported symbol (apsida_render_passport); its own copies of core and io stay
# hidden inside it.
add_library(apsida_passport MODULE PassportModule.cpp)
target_link_libraries(apsida_passport PRIVATE apsida_report)
apsida_program_module(apsida_passport)

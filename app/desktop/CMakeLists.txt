# apsida: the desktop application. Wires the document, the worker, the views and the table;
# processes nothing itself (core does, through core::processLog).
# The window and its parts as a library, so that the GUI tests drive the very same classes.
add_library(apsida_desktop STATIC
  AllanDialog.cpp
  Commands.cpp
  CompanyDefaults.cpp
  GridChooser.cpp
  MainWindow.cpp
  MainWindowActions.cpp
  MainWindowEdits.cpp
  MainWindowFiles.cpp
  PlanDialog.cpp
  Processor.cpp
  RunDocument.cpp
  RunMessages.cpp
  Screenshot.cpp
  SettingsDialog.cpp
  ToolModelEditor.cpp
  StaticStretch.cpp
  WellDataDialog.cpp
)
set_target_properties(apsida_desktop PROPERTIES AUTOMOC ON)
target_include_directories(apsida_desktop PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(apsida_desktop PUBLIC apsida_run apsida_views apsida_report apsida_geodesy apsida_io
                      apsida_core Qt6::Widgets Qt6::PrintSupport)
apsida_target_options(apsida_desktop)

add_executable(apsida main.cpp ${PROJECT_SOURCE_DIR}/app/LargeBlocks.cpp)
target_compile_definitions(apsida PRIVATE
  APSIDA_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
target_link_libraries(apsida PRIVATE apsida_desktop)
apsida_target_options(apsida)

# English and Russian (the trade's terms: shared/notes/glossary.md). `apsida_desktop_lupdate` refreshes
# the .ts files from the sources; the .qm files are built and embedded under :/i18n.
file(GLOB apsida_tr_sources ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${PROJECT_SOURCE_DIR}/views/*.cpp)
qt_add_translations(apsida_desktop
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/apsida_ru.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/apsida_en.ts
  SOURCES ${apsida_tr_sources}
  RESOURCE_PREFIX /i18n)
install(TARGETS apsida RUNTIME DESTINATION bin)

# apsida_text: core's messages and the readers' warnings worded for a user, in English or Russian,
# through Qt's translation (Qt Core only: the CLI links it without Qt Gui). The catalogues
# resources/translations/apsida_text_{en,ru}.ts are compiled by lrelease and embedded under
# :/i18n/text; `apsida_text_lupdate` refreshes them from the sources.
add_library(apsida_text STATIC
  MessageWords.cpp
  Numbers.cpp
  Wording.cpp
)
target_include_directories(apsida_text PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_text PUBLIC apsida_io apsida_core Qt6::Core)
apsida_target_options(apsida_text)
qt_add_translations(apsida_text
  TS_FILES ${PROJECT_SOURCE_DIR}/resources/translations/apsida_text_ru.ts
           ${PROJECT_SOURCE_DIR}/resources/translations/apsida_text_en.ts
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/MessageWords.cpp
          ${PROJECT_SOURCE_DIR}/app/cli/ProcessCommand.cpp
  RESOURCE_PREFIX /i18n/text)

# apsida_text_tests: the user's wording of core's messages and the readers' warnings (text/), and
# the Russian catalogues of the whole program (no message left untranslated, no Latin word outside
# the allow-list of tests/support/LatinWords.h). Label `text`.
add_executable(apsida_text_tests
  WordingTest.cpp
  CataloguesTest.cpp
)
target_include_directories(apsida_text_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(apsida_text_tests PRIVATE apsida_text GTest::gtest_main)
target_compile_definitions(apsida_text_tests PRIVATE
  APSIDA_RESOURCES_DIR="${APSIDA_RESOURCES_DIR}")
apsida_target_options(apsida_text_tests)
apsida_add_gtest(apsida_text_tests text)

# apsida_views_tests: the views layer's link-time facts. Label `views`.
add_executable(apsida_views_tests
  DependencyInfoTest.cpp
)
target_link_libraries(apsida_views_tests PRIVATE apsida_views GTest::gtest_main)
apsida_target_options(apsida_views_tests)
apsida_add_gtest(apsida_views_tests views)

add_executable(apsida_geodesy_tests
  GridProjectionTest.cpp
  GridSystemTest.cpp
)
target_link_libraries(apsida_geodesy_tests PRIVATE apsida_geodesy GTest::gtest_main)
apsida_target_options(apsida_geodesy_tests)
apsida_add_gtest(apsida_geodesy_tests geodesy)

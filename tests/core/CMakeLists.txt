add_executable(apsida_core_tests
  AccelerometerFitTest.cpp
  AllanDeviationTest.cpp
  AzimuthFormulasTest.cpp
  BenchTestTest.cpp
  ContinuousMonteCarloTest.cpp
  ContinuousStabilityTest.cpp
  ContinuousSurveyTest.cpp
  DecimationTest.cpp
  ConventionsTest.cpp
  EarthModelTest.cpp
  MessageTest.cpp
  MonteCarloTest.cpp
  MinimumCurvatureTest.cpp
  NearVerticalTest.cpp
  PositionStatisticsTest.cpp
  ProcessingTest.cpp
  QuadrantTest.cpp
  RateSolverTest.cpp
  RunSurveyTest.cpp
  ComparisonBudgetTest.cpp
  SegmenterTest.cpp
  SimulatorTest.cpp
  StationSolverTest.cpp
  SyntheticStation.cpp
  WeightingFunctionsTest.cpp
)
target_link_libraries(apsida_core_tests PRIVATE apsida_core GTest::gtest_main)
target_compile_definitions(apsida_core_tests PRIVATE APSIDA_SHARED_DIR="${APSIDA_SHARED_DIR}")
apsida_target_options(apsida_core_tests)
apsida_add_gtest(apsida_core_tests core)

# The long Monte Carlo of the station budget: 20000 draws per case (`ctest -L accuracy`).
add_test(NAME accuracy.station_monte_carlo
         COMMAND apsida_core_tests --gtest_filter=StationMonteCarlo*:Stations/StationMonteCarlo*)
set_tests_properties(accuracy.station_monte_carlo PROPERTIES
  LABELS accuracy ENVIRONMENT APSIDA_MC_DRAWS=20000 TIMEOUT 1800)

# End-to-end Monte Carlo of the point survey (simulator → segmentation → station). The suite is
# named PointSurveyEndToEnd so that the *MonteCarlo* filter above does not run it a second time.
target_sources(apsida_core_tests PRIVATE PointSurveyMonteCarloTest.cpp)
add_test(NAME accuracy.point_survey_monte_carlo
         COMMAND apsida_core_tests --gtest_filter=PointSurveyEndToEnd.*)
set_tests_properties(accuracy.point_survey_monte_carlo PROPERTIES
  LABELS accuracy ENVIRONMENT "APSIDA_MC_WELLS=400;APSIDA_MC_RATE=50" TIMEOUT 1800)

# The continuous survey's Monte Carlo on the paper's well: 200 draws per configuration at the
# paper's 100 Hz (CI runs the same tests with 100 draws at 20 Hz).
add_test(NAME accuracy.continuous_monte_carlo
         COMMAND apsida_core_tests --gtest_filter=ContinuousMonteCarlo*:Dwell/ContinuousMonteCarlo*)
set_tests_properties(accuracy.continuous_monte_carlo PROPERTIES
  LABELS accuracy ENVIRONMENT "APSIDA_CMC_RUNS=200;APSIDA_CMC_RATE=100" TIMEOUT 3600)

# The one-axis tool's own model (apsida-1ax) against Monte Carlo, and the error ellipses. CI: 60
# runs at 10 Hz with a loose check; `ctest -L accuracy`: 500 runs at the scenarios' own rates
# (100 Hz bystrinskoye, 50 Hz stations), within 15 %.
target_sources(apsida_core_tests PRIVATE ErrorEllipseTest.cpp OneAxisMonteCarloTest.cpp
  OneAxisUncertaintyTest.cpp PlannerTest.cpp PlanComparisonTest.cpp)
add_test(NAME accuracy.one_axis_monte_carlo
         COMMAND apsida_core_tests --gtest_filter=Scenario/OneAxisMonteCarlo*)
set_tests_properties(accuracy.one_axis_monte_carlo PROPERTIES
  LABELS accuracy ENVIRONMENT "APSIDA_1AX_RUNS=500;APSIDA_1AX_RATE=0" TIMEOUT 3600)

# apsida_core: the mathematics and the processing. Links Eigen and GeographicLib only;
# includes no Qt, no VTK and opens no files (tests/layering checks it).
add_library(apsida_core STATIC
  AccelerometerFit.cpp
  AllanDeviation.cpp
  NoiseProcesses.cpp
  AzimuthFormulas.cpp
  BenchTest.cpp
  Decimation.cpp
  ContinuousSurvey.cpp
  EarthModel.cpp
  ErrorPropagation.cpp
  ErrorModel.cpp
  ErrorEllipse.cpp
  OneAxisUncertainty.cpp
  PositionUncertainty.cpp
  WeightingFunctions.cpp
  MinimumCurvature.cpp
  NearVertical.cpp
  PointSurvey.cpp
  Processing.cpp
  PositionStatistics.cpp
  RateSolver.cpp
  RunComparison.cpp
  RunQc.cpp
  RunSurvey.cpp
  Segmenter.cpp
  SignalFilter.cpp
  StationSettings.cpp
  StationSolver.cpp
  StationState.cpp
  WellProfile.cpp
  SensorModel.cpp
  ProbeSimulator.cpp
  SimulationScenarios.cpp
)
add_library(apsida::core ALIAS apsida_core)
target_include_directories(apsida_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(apsida_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(apsida_core PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES})
apsida_target_options(apsida_core)

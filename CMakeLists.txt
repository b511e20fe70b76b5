cmake_minimum_required(VERSION 3.25)
# C is needed: Debian's VTK 9.1 exports VTK::mpi, which needs MPI::MPI_C.
project(Apsida VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Post-processing of one-axis gyroscopic inclinometer logs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(APSIDA_STRICT "Treat warnings as errors" OFF)
option(APSIDA_BUILD_VIEWS "Build the Qt6/VTK layer (views, desktop app)" ON)
option(APSIDA_BUILD_TESTS "Build the tests" ON)
option(APSIDA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
set(APSIDA_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(APSIDA_FUZZ "Build the libFuzzer targets (clang only; docs/FUZZING.md)" OFF)

# ---------------------------------------------------------------------------------------------
# Every Debian package is found here, once. Layers link only what is below them.
# ---------------------------------------------------------------------------------------------
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED)          # Find module only: GeographicLib_LIBRARIES
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(FastFloat REQUIRED)
find_package(pugixml REQUIRED)
find_package(PROJ REQUIRED CONFIG)
find_package(Threads REQUIRED)
# Qt Gui always: the well passport module (report/) is loaded by apsida-cli too.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui LinguistTools)
# Every static library goes into the passport module too (report/CMakeLists.txt).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(APSIDA_BUILD_VIEWS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets PrintSupport
                                           Test LinguistTools)
  find_package(MPI COMPONENTS C)              # before VTK: VTK::mpi needs MPI::MPI_C
  # Never GUISupportQt / RenderingQt / ViewsQt: Debian builds them against Qt5.
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources
               FiltersCore FiltersGeneral RenderingCore RenderingOpenGL2 RenderingUI
               RenderingFreeType RenderingAnnotation InteractionStyle ChartsCore
               ViewsContext2D RenderingContextOpenGL2 RenderingContext2D IOImage)
endif()
if(APSIDA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
endif()
if(APSIDA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(cmake/ApsidaWarnings.cmake)
include(cmake/ApsidaModule.cmake)

add_subdirectory(core)
add_subdirectory(geodesy)
add_subdirectory(io)
add_subdirectory(text)
add_subdirectory(report)
add_subdirectory(run)
if(APSIDA_BUILD_VIEWS)
  add_subdirectory(views)
endif()
add_subdirectory(app)
if(APSIDA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
add_subdirectory(installer)
if(APSIDA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

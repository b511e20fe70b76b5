# apsida_core: the mathematics, in parts that name what they own (each part's README.md). It links
# Eigen and GeographicLib only, includes no Qt, no VTK and opens no files; each part includes
# only the parts listed as its dependencies below (tests/CheckLayering.cmake checks both, reading
# the parts from the apsida_core_part calls of this file: keep each call's arguments plain names).
function(apsida_core_part part)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/*.cpp)
  add_library(apsida_core_${part} STATIC ${sources})
  target_include_directories(apsida_core_${part} PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(apsida_core_${part} SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
  target_link_libraries(apsida_core_${part} PUBLIC Eigen3::Eigen ${GeographicLib_LIBRARIES})
  foreach(dep ${ARGN})
    target_link_libraries(apsida_core_${part} PUBLIC apsida_core_${dep})
  endforeach()
  apsida_target_options(apsida_core_${part})
endfunction()

apsida_core_part(base)
apsida_core_part(sensor base)
apsida_core_part(segmentation base)
apsida_core_part(station base sensor)
apsida_core_part(continuous base sensor segmentation station)
apsida_core_part(trajectory base)
apsida_core_part(uncertainty base trajectory)
apsida_core_part(processing base sensor segmentation station continuous trajectory uncertainty)
apsida_core_part(simulation base sensor)

# The whole of core, for its users (io, geodesy, the front ends, the tests).
add_library(apsida_core INTERFACE)
target_link_libraries(apsida_core INTERFACE apsida_core_base apsida_core_sensor apsida_core_segmentation apsida_core_station apsida_core_continuous apsida_core_trajectory apsida_core_uncertainty apsida_core_processing apsida_core_simulation)
add_library(apsida::core ALIAS apsida_core)

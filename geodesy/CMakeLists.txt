# apsida_geodesy: grid coordinates of the trajectory (conventions §7). UTM through GeographicLib;
# Gauss–Krüger (SK-42, GSK-2011) and any projected CRS by EPSG code through PROJ, which reads only
# its own database proj.db (network access switched off). No Qt, no VTK (tests/layering checks).
add_library(apsida_geodesy STATIC
  GridProjection.cpp
  GridSystem.cpp
  ProjContext.cpp
)
add_library(apsida::geodesy ALIAS apsida_geodesy)
target_include_directories(apsida_geodesy PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(apsida_geodesy PUBLIC apsida_core PRIVATE PROJ::proj)
apsida_target_options(apsida_geodesy)

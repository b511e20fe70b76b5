# apsida_geodesy: grid coordinates of the trajectory (conventions §7). UTM through GeographicLib;
# Gauss–Krüger (SK-42, GSK-2011) and any projected CRS by EPSG code through PROJ, which reads only
# its own database proj.db (network access switched off). No Qt, no VTK (tests/layering checks).
# PROJ is not linked: ProjContext.cpp loads its soname on first use (dlopen), so a program that
# never leaves UTM does not load PROJ and its many dependencies (issue 17: start-up time).
add_library(apsida_geodesy STATIC
  GridProjection.cpp
  GridSystem.cpp
  ProjContext.cpp
)
add_library(apsida::geodesy ALIAS apsida_geodesy)
target_include_directories(apsida_geodesy PUBLIC ${PROJECT_SOURCE_DIR})
get_target_property(apsida_proj_soname PROJ::proj IMPORTED_SONAME_NONE)
if(NOT apsida_proj_soname)
  get_target_property(apsida_proj_soname PROJ::proj IMPORTED_SONAME)
endif()
if(NOT apsida_proj_soname)
  message(FATAL_ERROR "PROJ::proj names no soname (IMPORTED_SONAME): cannot load it on demand")
endif()
set(APSIDA_PROJ_SONAME "${apsida_proj_soname}" PARENT_SCOPE)
target_compile_definitions(apsida_geodesy PRIVATE APSIDA_PROJ_SONAME="${apsida_proj_soname}")
target_include_directories(apsida_geodesy SYSTEM PRIVATE
  $<TARGET_PROPERTY:PROJ::proj,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(apsida_geodesy PUBLIC apsida_core PRIVATE ${CMAKE_DL_LIBS})
apsida_target_options(apsida_geodesy)

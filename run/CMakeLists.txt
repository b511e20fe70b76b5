# apsida_run: one run, shared by both front ends (apsida-cli and the desktop): the log read as it
# is, the settings mapped onto core's, processing, the grid trajectory, the description of the
# processing parameters, the exports (one dispatch) and the passport, committed together.
# QtCore only (QString for the passport's interface, translations); the passport itself is the
# module libapsida_passport.so (report/), loaded only when a passport is asked for.
configure_file(Version.h.in ${PROJECT_BINARY_DIR}/generated/run/Version.h @ONLY)

add_library(apsida_run STATIC
  Run.cpp
  Outputs.cpp
  PlanOutputs.cpp
  PassportModule.cpp
)
target_include_directories(apsida_run PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(apsida_run PUBLIC apsida_geodesy apsida_io apsida_core Qt6::Core
                      PRIVATE ${CMAKE_DL_LIBS})
# The build tree's module, the last place run/PassportModule looks (an installed program finds
# it in <bindir>/../lib/apsida).
target_compile_definitions(apsida_run PRIVATE
  APSIDA_PASSPORT_MODULE_BUILD_PATH="$<TARGET_FILE:apsida_passport>")
add_dependencies(apsida_run apsida_passport)
apsida_target_options(apsida_run)

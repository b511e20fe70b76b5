# apsida_coverage: the coverage of the stated accuracy on simulated runs of a real tool
# (CoverageStudy.cpp). Short runs with fixed seeds in CI (label core); the long ones behind
# `ctest -L accuracy`; docs/ACCURACY.md gives the commands and their tables.
add_executable(apsida_coverage CoverageStudy.cpp)
target_link_libraries(apsida_coverage PRIVATE apsida_core)
apsida_target_options(apsida_coverage)

# apsida_plan_check: the planner's promise (PlanCheck.cpp): the recommended programme of each
# bundled plan and the programmes one notch cheaper, simulated with a new tool per run and scored
# against the truth. CI: a short fixed-seed run (label core); `ctest -L accuracy`: 100 runs per
# plan; docs/ACCURACY.md gives the commands and their tables.
add_executable(apsida_plan_check PlanCheck.cpp)
target_link_libraries(apsida_plan_check PRIVATE apsida_core)
apsida_target_options(apsida_plan_check)
add_test(NAME core.plan_check_short
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/bystrinskoye-690.csv
                 --latitude 61.1 --tolerance-h 1.1 --runs 20 --rate 10 --seed 1 --check)
set_tests_properties(core.plan_check_short PROPERTIES LABELS core ENVIRONMENT APSIDA_MC_THREADS=2
                     TIMEOUT 300)
add_test(NAME accuracy.plan_check_bystrinskoye
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/bystrinskoye-690.csv
                 --latitude 61.1 --tolerance-h 1.1 --runs 100 --rate 10 --check --ladder)
add_test(NAME accuracy.plan_check_vertical_top
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/vertical-top-build-60.csv
                 --latitude 58 --tolerance-h 5 --runs 100 --rate 10 --check --ladder)
add_test(NAME accuracy.plan_check_deviated
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/deviated-2700.csv
                 --latitude 61 --tolerance-h 8 --runs 100 --rate 10 --check --ladder)
# The continuous programme of each plan, 100 runs (the planner's continuous prediction is itself
# one simulated run of the programme; the runs here are seeded apart from it).
foreach(plan bystrinskoye-690:61.1:1.1 vertical-top-build-60:58:8 deviated-2700:61:20)
  string(REPLACE ":" ";" parts ${plan})
  list(GET parts 0 name)
  list(GET parts 1 latitude)
  list(GET parts 2 tolerance)
  add_test(NAME accuracy.plan_check_continuous_${name}
           COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/${name}.csv --latitude ${latitude}
                   --tolerance-h ${tolerance} --mode continuous --runs 100 --rate 10 --seed 1001
                   --check)
  set_tests_properties(accuracy.plan_check_continuous_${name} PROPERTIES LABELS accuracy
                       TIMEOUT 3600)
endforeach()
set_tests_properties(accuracy.plan_check_bystrinskoye accuracy.plan_check_vertical_top
                     accuracy.plan_check_deviated PROPERTIES LABELS accuracy TIMEOUT 3600)

# CI: short runs with fixed seeds, a new tool per run. A few dozen runs scatter more than the 200
# of the long ones, so their bands are wider (--bands: inside 95 % within 85–100 %, rms of the
# normalised error within 0.75–1.3); an optimistic σ of the kind issue 13 found (rms 1.5–38)
# fails them as an inflated one (rms < 0.75) does.
foreach(kind point continuous)
  add_test(NAME coverage.${kind}_short
    COMMAND apsida_coverage ${kind} --runs 40 --seed 7 --spread 0.7,1.3 --check
            --bands 0.85,1.0,0.75,1.3)
  set_tests_properties(coverage.${kind}_short PROPERTIES LABELS core TIMEOUT 600)
endforeach()

# `ctest -L accuracy`: 200 runs per kind and variant, the issue's bands (90–98 %, 0.85–1.2):
# the data sheet's magnitudes, spread 0.7–1.3× per run, Student-t(5) draws, both at once; the
# idealised tool. docs/ACCURACY.md gives their tables.
foreach(kind point continuous stations)
  foreach(name plain spread heavy spread_heavy idealised)
    set(args "")
    if(name STREQUAL "spread")
      set(args --spread 0.7,1.3)
    elseif(name STREQUAL "heavy")
      set(args --heavy)
    elseif(name STREQUAL "spread_heavy")
      set(args --spread 0.7,1.3 --heavy)
    elseif(name STREQUAL "idealised")
      set(args --idealised)
    endif()
    add_test(NAME accuracy.coverage_${kind}_${name}
      COMMAND apsida_coverage ${kind} --runs 200 --seed 1000 ${args} --check)
    set_tests_properties(accuracy.coverage_${kind}_${name} PROPERTIES
      LABELS accuracy TIMEOUT 3600)
  endforeach()
endforeach()

# The in-run / out-run expected band (issue 14): pairs surveyed in and out by one tool (a new tool
# per pair), every difference out − in against ±2σ of its expected band (core::expectComparison);
# scored: the share inside ±2σ and the rms difference over the rms σ. CI: 60 pairs at 10 Hz
# (label core, a few seconds; one pair's 67 rows are strongly correlated, so the bands are wider:
# 85–100 % inside, ratio 0.8–1.25); `ctest -L accuracy`: 200 pairs, the issue's bands.
# docs/ACCURACY.md gives the figures.
add_test(NAME coverage.inout_short
         COMMAND apsida_coverage inout --runs 60 --rate 10 --seed 7 --check
                 --bands 0.85,1.0,0.8,1.25)
set_tests_properties(coverage.inout_short PROPERTIES LABELS core
                     ENVIRONMENT APSIDA_MC_THREADS=2 TIMEOUT 300)
add_test(NAME accuracy.coverage_inout
         COMMAND apsida_coverage inout --runs 200 --rate 10 --seed 1000 --check)
set_tests_properties(accuracy.coverage_inout PROPERTIES LABELS accuracy TIMEOUT 3600)

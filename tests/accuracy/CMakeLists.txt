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
                 --latitude 61.1 --tolerance-h 1.1 --runs 100 --rate 10 --check)
add_test(NAME accuracy.plan_check_vertical_top
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/vertical-top-build-60.csv
                 --latitude 58 --tolerance-h 5 --runs 100 --rate 10 --check)
add_test(NAME accuracy.plan_check_deviated
         COMMAND apsida_plan_check ${APSIDA_RESOURCES_DIR}/plans/deviated-2700.csv
                 --latitude 61 --tolerance-h 8 --runs 100 --rate 10 --check)
set_tests_properties(accuracy.plan_check_bystrinskoye accuracy.plan_check_vertical_top
                     accuracy.plan_check_deviated PROPERTIES LABELS accuracy TIMEOUT 3600)

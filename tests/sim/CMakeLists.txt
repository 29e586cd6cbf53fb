# SPDX-License-Identifier: MIT
# Sim-layer tests, one executable. Add generic sources to the first list; the CVODE tests need
# the aug::cvode target, which exists only with AUG_WITH_SUNDIALS=ON (test_second_plant.cpp has
# a CVODE case compiled when AUG_TEST_WITH_CVODE is 1).
set(aug_sim_test_sources test_rk4.cpp test_metrics.cpp test_second_plant.cpp test_ocean.cpp test_energy.cpp test_yo_log.cpp test_actuators.cpp
                          test_sensors.cpp)
set(aug_sim_test_libs "")
if(TARGET aug::cvode)
  list(APPEND aug_sim_test_sources test_cvode.cpp test_closed_loop.cpp)
  list(APPEND aug_sim_test_libs aug::cvode)
endif()
aug_add_catch_test(aug_tests_sim ${aug_sim_test_sources} SANITIZE LIBS ${aug_sim_test_libs})
if(TARGET aug::cvode)
  target_compile_definitions(aug_tests_sim PRIVATE AUG_TEST_WITH_CVODE=1)
endif()
# Flies the runner as the apps do (aug_scenario_run: the simulation compiled once).
if(TARGET aug::cvode AND TARGET aug_scenario_run)
  aug_add_catch_test(aug_tests_sim_no_alloc test_no_alloc_sim.cpp
                     ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp
                     LIBS aug::cvode aug_scenario_run)
endif()
aug_add_catch_test(aug_tests_sim_flight test_prescribed_flight.cpp SANITIZE)

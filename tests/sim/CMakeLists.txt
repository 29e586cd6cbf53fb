# Sim-layer tests, one executable. Add generic sources to the first list; the CVODE tests need
# the aug::cvode target, which exists only with AUG_WITH_SUNDIALS=ON.
set(aug_sim_test_sources test_rk4.cpp test_metrics.cpp)
set(aug_sim_test_libs "")
if(TARGET aug::cvode)
  list(APPEND aug_sim_test_sources test_cvode.cpp test_closed_loop.cpp)
  list(APPEND aug_sim_test_libs aug::cvode)
endif()
aug_add_catch_test(aug_tests_sim ${aug_sim_test_sources} LIBS ${aug_sim_test_libs})
if(TARGET aug::cvode)
  aug_add_catch_test(aug_tests_sim_no_alloc test_no_alloc_sim.cpp
                     ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp LIBS aug::cvode)
endif()

# SPDX-License-Identifier: MIT
aug_add_catch_test(aug_tests_control test_sign_functions.cpp test_super_twisting.cpp
                   test_generalized_super_twisting.cpp test_variable_gain_super_twisting.cpp
                   test_output_limits.cpp test_fault_handling.cpp test_float_double.cpp
                   test_glider_controllers.cpp test_algorithm_list.cpp
                   test_cascade_compensation.cpp test_pitch_reference_shaper.cpp
                   test_disturbance_bounds.cpp test_cascade_multirate.cpp
                   test_in_place_init.cpp SANITIZE)

# The counting allocator (tests/support) replaces the global operator new: its own executable.
# EIGEN_RUNTIME_NO_MALLOC is defined in test_glider_no_alloc.cpp, the only source using Eigen.
aug_add_catch_test(aug_tests_control_no_alloc test_no_allocation.cpp test_glider_no_alloc.cpp
                   ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)

# Control at the autopilot's own sample time: zero-order hold, discrete Riccati equation, the
# sampled pitch model, the LQI, discrete sliding-mode and pilot pitch laws. One translation unit:
# each file instantiates the same designs (the DARE, EigenSolver of 5x5 and 7x7), which is most
# of its compile time.
aug_add_catch_test(aug_tests_control_autopilot test_zero_order_hold.cpp test_discrete_riccati.cpp
                   test_lqi_pitch.cpp test_pilot_pitch.cpp test_lqi_nonlinear.cpp
                   test_discrete_sliding_pitch.cpp test_holding_law.cpp UNITY)

# The vertical-speed guidance (outer loop on the ballast reference), float and double.
aug_add_catch_test(aug_tests_guidance test_vertical_speed_guidance.cpp SANITIZE)

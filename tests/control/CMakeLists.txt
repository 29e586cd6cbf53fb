aug_add_catch_test(aug_tests_control test_sign_functions.cpp test_super_twisting.cpp
                   test_generalized_super_twisting.cpp test_variable_gain_super_twisting.cpp
                   test_output_limits.cpp test_fault_handling.cpp)

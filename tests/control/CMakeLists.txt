aug_add_catch_test(aug_tests_control test_sign_functions.cpp test_super_twisting.cpp
                   test_generalized_super_twisting.cpp test_variable_gain_super_twisting.cpp
                   test_output_limits.cpp test_fault_handling.cpp test_float_double.cpp
                   test_glider_controllers.cpp)

# Replaces the global operator new: its own executable. The control headers use no Eigen, so
# EIGEN_RUNTIME_NO_MALLOC has nothing to guard here.
aug_add_catch_test(aug_tests_control_no_alloc test_no_allocation.cpp)
# `--target aug_tests_control` builds both, so `ctest -R control` finds every executable.
add_dependencies(aug_tests_control aug_tests_control_no_alloc)
# The glider controllers (Eigen state): EIGEN_RUNTIME_NO_MALLOC is defined in the source.
aug_add_catch_test(aug_tests_control_glider_no_alloc test_glider_no_alloc.cpp)
add_dependencies(aug_tests_control aug_tests_control_glider_no_alloc)

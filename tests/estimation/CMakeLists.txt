# SPDX-License-Identifier: MIT
aug_add_catch_test(aug_tests_estimation test_glider_ekf.cpp SANITIZE)

# The counting allocator (tests/support) replaces the global operator new: its own executable.
aug_add_catch_test(aug_tests_estimation_no_alloc test_glider_ekf_no_alloc.cpp
                   ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)

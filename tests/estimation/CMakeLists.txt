# SPDX-License-Identifier: MIT
aug_add_catch_test(aug_tests_estimation test_glider_ekf.cpp)

# The counting allocator (tests/support) replaces the global operator new: its own executable.
aug_add_catch_test(aug_tests_estimation_no_alloc test_glider_ekf_no_alloc.cpp
                   ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
# `--target aug_tests_estimation` builds both, so `ctest -R estimation` finds every executable.
add_dependencies(aug_tests_estimation aug_tests_estimation_no_alloc)

# SPDX-License-Identifier: MIT
aug_add_catch_test(aug_tests_model test_parameters.cpp test_glider.cpp test_trim.cpp test_linearize.cpp
  test_pitch_sensitivity.cpp SANITIZE)
aug_add_catch_test(aug_tests_model_flight test_prescribed_pitch.cpp test_steady_glide.cpp test_slocum_polar.cpp
  test_actuator_reach.cpp SANITIZE)

# SPDX-License-Identifier: MIT
# The long tests' run times in seconds (the slower of the Release and the sanitizer pass on an
# idle core, rounded up), as ctest COST: a first `ctest -j` (no Testing/Temporary/CTestCostData.txt
# yet, as in a clean clone) then starts them first instead of finding one of them last, alone on
# one core. Only the order depends on this list: a test renamed or removed loses its place, never
# its run (ctest ignores properties of a test it does not have). Later runs use ctest's own
# measured costs. This directory comes last in tests/CMakeLists.txt, so that the Catch2 cases,
# which ctest only learns when it runs, exist when the file is read.
set(aug_costs
    "aug_tests_apps:no shipped scenario flies above the sea surface" 30
    "aug_tests_apps:the 5-yo sawtooth completes with STW (CVODE)" 30
    "aug_tests_apps:the 5-yo sawtooth completes with VGSTW (CVODE)" 30
    "fuzz_scenario_reader" 55
    "tools_plot_traces" 40
    "aug_tests_apps:the sheared-current sawtooth: drift over ground, glide through the water" 10
    "aug_tests_apps:the 5-yo sawtooth completes with STW (RK4)" 5
    "aug_tests_apps:the 5-yo sawtooth completes with VGSTW (RK4)" 5
    "format_check" 20
    "apps_reference_metrics" 10
    "aug_tests_apps:model mismatch: 20 seeded plants, every hydrodynamic coefficient +-30 % and the added masses +-20 % in the plant only, fly the shipped manoeuvres" 10
    "embedded_firmware" 8
    "apps_reliability_concurrent" 7
    "aug_tests_apps:guidance on a mission: each leg's depth rate held through a thermocline" 20
    "aug_tests_apps:the mission's legs switch on the true depth, at the band's edges" 6
    "aug_tests_apps:sensors and the EKF in the loop: datasheet noise, v1 and v3 not measured" 6)
set(file ${CMAKE_CURRENT_BINARY_DIR}/aug_test_costs.cmake)
set(text "# Written by tests/cost/CMakeLists.txt\n")
while(aug_costs)
  list(POP_FRONT aug_costs test seconds)
  string(APPEND text "set_tests_properties([==[${test}]==] PROPERTIES COST ${seconds})\n")
endwhile()
file(WRITE ${file} "${text}")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})

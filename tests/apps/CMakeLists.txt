# SPDX-License-Identifier: MIT
# End-to-end tests of the command-line tools: exit codes and output.
if(NOT TARGET aug_trim)
  return()
endif()

# aug_add_cli_test(<name> EXIT <rc> [STDOUT regex] [STDERR regex] COMMAND <args...>)
function(aug_add_cli_test name)
  cmake_parse_arguments(ARG "" "EXIT;STDOUT;STDERR" "COMMAND" ${ARGN})
  set(defs -DEXPECT_RC=${ARG_EXIT})
  if(DEFINED ARG_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  if(DEFINED ARG_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  string(REPLACE ";" "|" cmd "${ARG_COMMAND}")  # RunExpect.cmake splits on |
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCMD=${cmd}" ${defs} -P
                                ${PROJECT_SOURCE_DIR}/cmake/RunExpect.cmake)
  # In the sanitizer suite when its program is (tests/CMakeLists.txt).
  list(GET ARG_COMMAND 0 program)
  if(program MATCHES "TARGET_FILE:([A-Za-z0-9_]+)>" AND CMAKE_MATCH_1 IN_LIST AUG_SANITIZER_PROGRAMS)
    set_tests_properties(${name} PROPERTIES LABELS sanitize)
  endif()
endfunction()

set(num "-?[0-9.]+(e-?[0-9]+)?")
aug_add_cli_test(apps_trim_dive EXIT 0
  STDOUT "^\\{\"theta\": -0\\.4010304[0-9]*, \"alpha\": 0\\.0353019[0-9]*, \"xi\": ${num}, \"m_em\": 0\\.0473491[0-9]*, \"m_b\": 1\\.0473491[0-9]*, \"r_p1\": 0\\.0198302[0-9]*, \"v1\": ${num}, \"v3\": ${num}\\}\n$"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle -25 --speed 0.3)
aug_add_cli_test(apps_trim_climb EXIT 0 STDOUT "\"m_b\": 0\\.9526508"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle 25)
aug_add_cli_test(apps_trim_too_shallow EXIT 1 STDERR "too shallow.*shallowest feasible glide angle is -6\\.31"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle -5)
aug_add_cli_test(apps_trim_nan EXIT 1 STDERR "glide-angle nan.*finite"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle nan)
aug_add_cli_test(apps_trim_bad_speed EXIT 1 STDERR "--speed 0 m/s refused"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle 25 --speed 0)
# Overflowing trims: a speed outside 0 < V <= 5 m/s, or one whose trim would not be
# finite, is refused naming the option, never printed as inf/nan.
foreach(v 5.001 6 1e10 1e200 1e308 1.7976931348623157e308)
  aug_add_cli_test(apps_trim_speed_range_${v} EXIT 1
    STDERR "--speed [^ ]+ m/s refused: speed outside the model's valid range 0 < V <= 5 m/s"
    COMMAND $<TARGET_FILE:aug_trim> --glide-angle -25 --speed ${v})
  aug_add_cli_test(apps_linearize_speed_range_${v} EXIT 1
    STDERR "no steady glide: --speed [^ ]+ m/s refused: speed outside the model's valid range"
    COMMAND $<TARGET_FILE:aug_linearize> --glide-angle -25 --speed ${v})
endforeach()
aug_add_cli_test(apps_trim_speed_max EXIT 0 STDOUT "^\\{\"theta\": -0\\.40103"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle -25 --speed 5)
aug_add_cli_test(apps_trim_not_a_number EXIT 2 STDERR "glide-angle"
  COMMAND $<TARGET_FILE:aug_trim> --glide-angle abc)
aug_add_cli_test(apps_trim_missing_option EXIT 2 STDERR "required"
  COMMAND $<TARGET_FILE:aug_trim>)
aug_add_cli_test(apps_trim_help EXIT 0 STDOUT "--glide-angle.*--speed"
  COMMAND $<TARGET_FILE:aug_trim> --help)

# --- aug_sim: the scenario reader (unit tests) and the command line (end to end) ------------------
if(TARGET aug_sim)
  find_package(tomlplusplus REQUIRED)
  # aug_scenario_run: the simulation compiled once for the apps and these tests
  # (apps/run_scenario.hpp says why).
  aug_add_catch_test(aug_tests_apps test_scenario_file.cpp test_scenario_world.cpp test_mission.cpp
                     test_autopilot_cycle.cpp test_pitch_moment.cpp SANITIZE LIBS aug_scenario_run
                     tomlplusplus::tomlplusplus)
  aug_add_catch_test(aug_tests_reliability test_reliability.cpp
                     LIBS aug_scenario_run tomlplusplus::tomlplusplus)

  set(sim $<TARGET_FILE:aug_sim>)
  set(sim_scratch ${CMAKE_CURRENT_BINARY_DIR}/aug_sim_scratch)
  foreach(case outputs jobs unwritable rename_fails)
    add_test(NAME apps_sim_${case}
             COMMAND ${CMAKE_COMMAND} -DAUG_SIM=${sim} -DWORK=${sim_scratch}/${case} -DCASE=${case}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/SimOutputs.cmake)
    set_tests_properties(apps_sim_${case} PROPERTIES LABELS sanitize)
  endforeach()
  # Reliability: too-big runs, one file from two runs, late events, messages, signals, concurrent
  # runs into one folder, a full disk, SIGKILL's leftovers (tests/apps/reliability.py; 77 = skipped).
  foreach(case too_big same_stem late_event messages sigint sigterm concurrent full_disk sigkill
               hostile)
    aug_add_python_test(apps_reliability_${case} ${CMAKE_CURRENT_SOURCE_DIR}/reliability.py ${sim}
                        ${sim_scratch}/reliability_${case}
                        ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fixtures ${case})
    set_tests_properties(apps_reliability_${case} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
                                                             LABELS "reliability;sanitize")
  endforeach()
  # libFuzzer on the scenario reader and aug_sim's command line: tests/fuzz/Fuzz.cmake.
  include(${PROJECT_SOURCE_DIR}/tests/fuzz/Fuzz.cmake)
  aug_add_cli_test(apps_sim_help EXIT 0 STDOUT "--scenario" COMMAND ${sim} --help)
  # The shipped scenarios' metrics against the stored reference (tolerance in the script).
  aug_add_python_test(apps_reference_metrics ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_metrics.py
                      ${sim} ${sim_scratch}/reference)
  set_tests_properties(apps_reference_metrics PROPERTIES TIMEOUT 600)
  # docs/aug_sim.md's table of trace columns is generated from the code (scripts/results.sh).
  add_test(NAME docs_trace_columns
           COMMAND ${CMAKE_COMMAND} -DAUG_SIM=${sim} -DDOC=${PROJECT_SOURCE_DIR}/docs/aug_sim.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/TraceColumnsDoc.cmake)
  aug_add_cli_test(apps_sim_list EXIT 0
    STDOUT "(^|\n)disturbance +[^\n]*disturbance[.]toml\n.*(^|\n)nominal +[^\n]*nominal[.]toml\n.*(^|\n)parameter_variation +[^\n]*parameter_variation[.]toml\n"
    COMMAND ${sim} --list)
  aug_add_cli_test(apps_sim_unknown_option EXIT 2 STDERR "--bogus" COMMAND ${sim} --bogus)
  aug_add_cli_test(apps_sim_no_scenario EXIT 2 STDERR "--scenario is required" COMMAND ${sim})
  aug_add_cli_test(apps_sim_outer_sample_time_not_multiple EXIT 2
    STDERR "--outer-sample-time.*must be a whole multiple"
    COMMAND ${sim} --scenario nominal --outer-sample-time 0.0015 --duration 0.01)
  aug_add_cli_test(apps_sim_cascade_outer_sample_time_not_multiple EXIT 2
    STDERR "cascade.lqi.outer_sample_time.*must be a whole multiple.*--sample-time"
    COMMAND ${sim} --scenario pitch_moment_step --sample-time 0.003 --duration 0.01)
  aug_add_cli_test(apps_sim_unknown_scenario EXIT 2
    STDERR "unknown scenario 'no_such_scenario' \\(known:[^)]* nominal "
    COMMAND ${sim} --scenario no_such_scenario --out ${sim_scratch}/usage)
  foreach(ts 0 -1 nan)
    aug_add_cli_test(apps_sim_sample_time_${ts} EXIT 2 STDERR "--sample-time ${ts}: must be a finite number > 0"
      COMMAND ${sim} --scenario nominal --sample-time ${ts} --out ${sim_scratch}/usage)
  endforeach()
  aug_add_cli_test(apps_sim_malformed_file EXIT 2
    STDERR "unknown_key\\.toml: key 'durration' \\(line 3\\): unknown key"
    COMMAND ${sim} --scenario ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fixtures/unknown_key.toml
            --out ${sim_scratch}/usage)
  # A second plant through aug_sim's runner: aug_sim_pendulum registers the glider and the
  # pendulum (pendulum_app.hpp; docs/development.md "Adding a plant").
  find_package(CLI11 CONFIG REQUIRED)
  find_package(Threads REQUIRED)
  add_executable(aug_sim_pendulum aug_sim_pendulum.cpp)
  target_link_libraries(aug_sim_pendulum PRIVATE aug_scenario_run CLI11::CLI11
                                                 tomlplusplus::tomlplusplus Threads::Threads
                                                 aug_project_options)
  target_compile_definitions(
    aug_sim_pendulum PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios"
                             AUG_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aug/scenarios")
  set(sim_pendulum $<TARGET_FILE:aug_sim_pendulum>)
  set(fixtures ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fixtures)
  add_test(NAME apps_sim_pendulum_outputs
           COMMAND ${CMAKE_COMMAND} -DAUG_SIM=${sim_pendulum} -DWORK=${sim_scratch}/pendulum
                   -DFIXTURE=${fixtures}/pendulum.toml
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/PendulumOutputs.cmake)
  aug_add_cli_test(apps_sim_pendulum_flies_glider EXIT 0
    STDOUT "(^|\n)nominal +cascade +stw .*traces and metrics\\.csv written to"
    COMMAND ${sim_pendulum} --scenario nominal --duration 1 --out ${sim_scratch}/pendulum_glider)
  aug_add_cli_test(apps_sim_pendulum_unknown_plant EXIT 2
    STDERR "unknown_plant\\.toml: key 'plant_type' \\(line 1\\): unknown plant 'x' \\(known: glider, pendulum\\)"
    COMMAND ${sim_pendulum} --scenario ${fixtures}/unknown_plant.toml --out ${sim_scratch}/usage)
  aug_add_cli_test(apps_sim_pendulum_wrong_type EXIT 2
    STDERR "pendulum_wrong_type\\.toml: key 'sample_time' \\(line 4\\): expected a number, got a string"
    COMMAND ${sim_pendulum} --scenario ${fixtures}/pendulum_wrong_type.toml --out ${sim_scratch}/usage)
  aug_add_cli_test(apps_sim_pendulum_glider_option EXIT 2
    STDERR "pendulum\\.toml: --structure does not apply to plant pendulum"
    COMMAND ${sim_pendulum} --scenario ${fixtures}/pendulum.toml --structure paper
            --out ${sim_scratch}/usage)
  # The glider's reader accepts plant_type = "glider" and refuses another plant's file (aug_mc).
  aug_add_cli_test(apps_sim_plant_type_glider EXIT 0
    STDOUT "(^|\n)plant_type_glider +paper +stw "
    COMMAND ${sim} --scenario ${fixtures}/plant_type_glider.toml --out ${sim_scratch}/plant_type)
  if(TARGET aug_mc)
    aug_add_cli_test(apps_mc_plant_type_pendulum EXIT 2
      STDERR "pendulum\\.toml: key 'plant_type' \\(line 3\\): the glider's reader reads only \"glider\" files, got 'pendulum'"
      COMMAND $<TARGET_FILE:aug_mc> --scenario ${fixtures}/pendulum.toml --draws 1
              --out ${sim_scratch}/usage_mc)
  endif()
  # aug_sim registers the glider only.
  aug_add_cli_test(apps_sim_plant_not_registered EXIT 2
    STDERR "pendulum\\.toml: key 'plant_type' \\(line 3\\): unknown plant 'pendulum' \\(known: glider\\)"
    COMMAND ${sim} --scenario ${fixtures}/pendulum.toml --out ${sim_scratch}/usage)
  # aug_mc: determinism over threads and shards, resume, refusals (monte_carlo.py).
  aug_add_catch_test(aug_tests_uncertainty test_uncertainty.cpp SANITIZE
                     LIBS aug_scenario_run tomlplusplus::tomlplusplus)
  if(TARGET aug_mc)
    foreach(case jobs shards resume refusals sim success)
      aug_add_python_test(apps_mc_${case} ${CMAKE_CURRENT_SOURCE_DIR}/monte_carlo.py
                          $<TARGET_FILE:aug_mc> ${sim} ${sim_scratch}/mc_${case}
                          ${PROJECT_SOURCE_DIR} ${case})
      set_tests_properties(apps_mc_${case} PROPERTIES TIMEOUT 300)
    endforeach()
    if(TARGET aug_tune)
      aug_add_python_test(apps_tune ${CMAKE_CURRENT_SOURCE_DIR}/monte_carlo.py
                          $<TARGET_FILE:aug_mc> ${sim} ${sim_scratch}/tune ${PROJECT_SOURCE_DIR}
                          tune $<TARGET_FILE:aug_tune>)
      set_tests_properties(apps_tune PROPERTIES TIMEOUT 300)
    endif()
  endif()
endif()

# aug_linearize shows the paper law's weakness: the dive's zero dynamics are unstable.
aug_add_cli_test(apps_linearize_dive EXIT 0
  STDOUT "\"zero_dynamics\".*\"re\": 0\\.078.*\"im\": 14\\.69.*\"stable\": false"
  COMMAND $<TARGET_FILE:aug_linearize> --glide-angle -25)
aug_add_cli_test(apps_linearize_climb EXIT 0
  STDOUT "\"locked_mass\".*\"stable\": true.*\"zero_dynamics\".*\"re\": -0\\.082.*\"stable\": true"
  COMMAND $<TARGET_FILE:aug_linearize> --glide-angle 25)
aug_add_cli_test(apps_linearize_infeasible EXIT 1 STDERR "no steady glide"
  COMMAND $<TARGET_FILE:aug_linearize> --glide-angle 3)

# --- aug_calibrate: the field validation (docs/field-validation.md) ------------------------------
if(TARGET aug_calibrate)
  set(cal $<TARGET_FILE:aug_calibrate>)
  set(field_data ${PROJECT_SOURCE_DIR}/data/field/comet_2016.csv)
  set(field_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/field_fixtures)
  aug_add_python_test(apps_calibrate_field ${CMAKE_CURRENT_SOURCE_DIR}/check_calibration.py ${cal})
  set_tests_properties(apps_calibrate_field PROPERTIES TIMEOUT 300)
  aug_add_cli_test(apps_calibrate_missing_column EXIT 1
    STDERR "missing column 'buoyancy_drive_cm3'"
    COMMAND ${cal} --data ${field_fixtures}/missing_column.csv)
  aug_add_cli_test(apps_calibrate_non_monotonic_time EXIT 1
    STDERR "line 15: time_s = [0-9.]+ does not increase.*strictly monotonic"
    COMMAND ${cal} --data ${field_fixtures}/non_monotonic_time.csv)
  aug_add_cli_test(apps_calibrate_no_bounds EXIT 2
    STDERR "--fit C_d0: parameter 'C_d0' has no bounds"
    COMMAND ${cal} --data ${field_data} --fit C_d0)
  aug_add_cli_test(apps_calibrate_one_bound EXIT 2
    STDERR "parameter 'V_g' needs both bounds"
    COMMAND ${cal} --data ${field_data} --fit V_g:0.06)
  aug_add_cli_test(apps_calibrate_empty_window EXIT 2
    STDERR "--train 0:0.001: the training window holds 0 samples.*empty window"
    COMMAND ${cal} --data ${field_data} --fit C_d0:0.1:0.3 --train 0:0.001)
  aug_add_cli_test(apps_calibrate_unknown_parameter EXIT 2
    STDERR "unknown parameter 'C_L'"
    COMMAND ${cal} --data ${field_data} --fit C_L:0:1)
  aug_add_cli_test(apps_calibrate_bound_out_of_range EXIT 2
    STDERR "kappa = 1 1/Pa outside"
    COMMAND ${cal} --data ${field_data} --fit kappa:0:1)
  aug_add_cli_test(apps_calibrate_set_out_of_range EXIT 2
    STDERR "--set V_g=-1: V_g = -1 m\\^3 outside"
    COMMAND ${cal} --data ${field_data} --set V_g=-1)
  aug_add_cli_test(apps_calibrate_missing_file EXIT 1 STDERR "--data /nonexistent.csv: cannot be opened"
    COMMAND ${cal} --data /nonexistent.csv)
endif()

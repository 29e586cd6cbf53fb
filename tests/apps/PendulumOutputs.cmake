# SPDX-License-Identifier: MIT
# cmake -DAUG_SIM=<aug_sim_pendulum> -DWORK=<scratch folder> -DFIXTURE=<pendulum.toml> -P PendulumOutputs.cmake
# What aug_sim writes for a second plant: the pendulum's trace with its own columns, its metrics
# in metrics_pendulum.csv, and both plants' files when one command line mixes them.

function(fail)
  string(JOIN "" msg ${ARGN})
  message(FATAL_ERROR "pendulum: ${msg}")
endfunction()

function(run_sim out_var)
  execute_process(COMMAND ${AUG_SIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 300)
  if(NOT rc EQUAL 0)
    fail("${ARGN}: exit ${rc}\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  if(NOT err STREQUAL "")
    fail("${ARGN}: stderr is not empty:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/ExpectFiles.cmake)

# The pendulum alone: 10 s at 1 ms, one row per 0.1 s (101 rows and the header).
file(REMOVE_RECURSE ${WORK})
run_sim(out --scenario ${FIXTURE} --out ${WORK}/alone --jobs 2)
expect_files(${WORK}/alone pendulum_stw.csv metrics_pendulum.csv)
file(STRINGS ${WORK}/alone/pendulum_stw.csv lines)
list(LENGTH lines n)
list(GET lines 0 header)
list(GET lines 1 first)
if(NOT header STREQUAL "t,phi,phi_dot,phi_ref,torque,disturbance,s,z" OR NOT n EQUAL 102)
  fail("pendulum_stw.csv: header '${header}', ${n} lines (expected the pendulum's, 102)")
endif()
if(NOT first MATCHES "^0,0,0,1,")
  fail("pendulum_stw.csv: the first row does not start hanging at t = 0: ${first}")
endif()
file(READ ${WORK}/alone/metrics_pendulum.csv metrics)
# Settled within 2 % of the step in a few seconds; the final error is below 1e-4 rad.
set(num "[0-9.]+(e[-+]?[0-9]+)?")
set(row "pendulum,stw,ok,10,[0-9.]+e-(0[5-9]|[1-9][0-9]),[1-5](\\.[0-9]+)?,${num}\n")
if(NOT metrics MATCHES
   "^scenario,controller,status,t_end,final_error,settling_time,max_torque\n${row}$")
  fail("metrics_pendulum.csv:\n${metrics}")
endif()
if(NOT out MATCHES "\npendulum +stw +10\\.000 .* ok\ntraces and metrics_pendulum\\.csv written to")
  fail("stdout:\n${out}")
endif()

# Mixed with a glider scenario: each plant's metrics in its own file.
run_sim(out --scenario nominal --scenario ${FIXTURE} --controller stw --duration 1 --out
        ${WORK}/mixed)
expect_files(${WORK}/mixed nominal_stw.csv pendulum_stw.csv metrics.csv metrics_pendulum.csv)
file(STRINGS ${WORK}/mixed/metrics.csv glider)
list(LENGTH glider ng)
file(STRINGS ${WORK}/mixed/pendulum_stw.csv lines)
list(LENGTH lines n)
if(NOT ng EQUAL 2 OR NOT n EQUAL 12)
  fail("mixed: metrics.csv has ${ng} lines (expected 2), pendulum_stw.csv ${n} (expected 12)")
endif()
if(NOT out MATCHES "traces and metrics\\.csv, metrics_pendulum\\.csv written to")
  fail("mixed: stdout:\n${out}")
endif()

# SPDX-License-Identifier: MIT
# cmake -DAUG_SIM=<aug_sim> -DWORK=<scratch folder> -DCASE=<outputs|unwritable|rename_fails> -P SimOutputs.cmake
# End-to-end checks of what aug_sim writes: the files, their header and rows, the exit code,
# determinism, nothing written when the output folder is refused, no leftover *.partial files.

set(header "t,theta,omega2,v1,v3,r_p1,r_p1_dot,m_b,x,z,m_em,alpha,xi,V,theta_ref,m_em_ref,theta_target,w1,u_b,delta1,delta2,M_d,s1,s2,z1,z2,s_m,saturated,margin,theta_seen,omega2_seen,v1_seen,v3_seen,r_p1_seen,r_p1_dot_seen,m_b_seen,z_seen,rho,m_df,w_water,z_dot,z_dot_ref,u_water,leg,yo,xi_target,z_target,E_pump,E_drive,E_hotel")

function(fail)
  string(JOIN "" msg ${ARGN})
  message(FATAL_ERROR "${CASE}: ${msg}")
endfunction()

# run_sim(<expected rc> <stdout var> <stderr var> <args...>)
function(run_sim rc_expected out_var err_var)
  execute_process(COMMAND ${AUG_SIM} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err TIMEOUT 300)
  if(NOT "${rc}" STREQUAL "${rc_expected}")
    fail("aug_sim ${ARGN}: exit ${rc}, expected ${rc_expected}\n--- stdout:\n${out}\n--- stderr:\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

include(${CMAKE_CURRENT_LIST_DIR}/ExpectFiles.cmake)

# expect_trace(<file> [<lines>]): the header, a full first row, and at least 100 lines (or exactly
# <lines>: the default recording of 10 Hz).
function(expect_trace file)
  file(STRINGS ${file} first LIMIT_COUNT 1)
  if(NOT "${first}" STREQUAL "${header}")
    fail("${file}: header is\n  ${first}\nexpected\n  ${header}")
  endif()
  file(STRINGS ${file} lines LIMIT_COUNT 200)
  list(LENGTH lines n)
  if(ARGC GREATER 1 AND NOT n EQUAL ARGV1)
    fail("${file}: ${n} lines, expected ${ARGV1}")
  elseif(ARGC EQUAL 1 AND n LESS 100)
    fail("${file}: only ${n} lines")
  endif()
  list(GET lines 1 row)
  string(REGEX MATCHALL "," commas "${row}")
  list(LENGTH commas nc)
  string(REGEX MATCHALL "," header_commas "${header}")
  list(LENGTH header_commas nh)
  if(NOT nc EQUAL nh)
    fail("${file}: first row has ${nc} commas, expected ${nh} (as the header): ${row}")
  endif()
  if(NOT row MATCHES "^0,")
    fail("${file}: first row does not start at t = 0: ${row}")
  endif()
endfunction()

# expect_metrics(<file> <row regex>...): a header line and one line per regex, in order.
function(expect_metrics file)
  file(STRINGS ${file} lines)
  list(LENGTH lines n)
  list(LENGTH ARGN want)
  math(EXPR want "${want} + 1")
  if(NOT n EQUAL want)
    fail("${file}: ${n} lines, expected ${want}:\n${lines}")
  endif()
  list(GET lines 0 head)
  if(NOT head MATCHES "^scenario,.*controller,.*status,reference,t_end,first_exit_time,")
    fail("${file}: header ${head}")
  endif()
  set(i 1)
  foreach(re ${ARGN})
    list(GET lines ${i} row)
    if(NOT row MATCHES "${re}")
      fail("${file}: row ${i} is\n  ${row}\ndoes not match\n  ${re}")
    endif()
    math(EXPR i "${i} + 1")
  endforeach()
endfunction()

function(expect_same_folders a b)
  file(GLOB names RELATIVE ${a} ${a}/*)
  foreach(f ${names})
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a}/${f} ${b}/${f}
                    RESULT_VARIABLE differ)
    if(differ)
      fail("${a}/${f} and ${b}/${f} differ: the runs are not deterministic")
    endif()
  endforeach()
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(traces nominal_stw.csv nominal_vgstw.csv)

if(CASE STREQUAL "outputs")
  # The paper's single loop with the paper's step leaves the envelope early: exit 1, but every
  # file is written.
  run_sim(1 out err --scenario nominal --structure paper --pitch-reference step --thin 1
          --out ${WORK}/paper1)
  expect_files(${WORK}/paper1 ${traces} metrics.csv)
  foreach(t ${traces})
    expect_trace(${WORK}/paper1/${t})
  endforeach()
  expect_metrics(${WORK}/paper1/metrics.csv
                 "^nominal,paper,stw,rk4,sampled,envelope: [^,]* at t=[0-9.]+ s,"
                 "^nominal,paper,vgstw,rk4,sampled,envelope: [^,]* at t=[0-9.]+ s,")
  if(NOT out MATCHES "envelope")
    fail("the summary table does not report the envelope exit:\n${out}")
  endif()
  run_sim(1 out err --scenario nominal --structure paper --pitch-reference step --thin 1
          --out ${WORK}/paper2)
  expect_files(${WORK}/paper2 ${traces} metrics.csv)
  expect_same_folders(${WORK}/paper1 ${WORK}/paper2)

  # The default structure (cascade) flies: exit 0. Shortened to keep the files small (so the
  # pitch has not settled yet: off target, a warning); recorded at the default 10 Hz: the header,
  # t = 0, 0.1, ..., 3 s (31 rows).
  run_sim(0 out err --scenario nominal --duration 3 --out ${WORK}/cascade1)
  expect_files(${WORK}/cascade1 ${traces} metrics.csv)
  foreach(t ${traces})
    expect_trace(${WORK}/cascade1/${t} 32)
  endforeach()
  set(off "off target: the pitch never settled within 2 % of its step [^,]*")
  expect_metrics(${WORK}/cascade1/metrics.csv "^nominal,cascade,stw,rk4,sampled,${off},given,3,nan,"
                 "^nominal,cascade,vgstw,rk4,sampled,${off},given,3,nan,")
  run_sim(0 out err --scenario nominal --duration 3 --out ${WORK}/cascade2)
  expect_same_folders(${WORK}/cascade1 ${WORK}/cascade2)

elseif(CASE STREQUAL "jobs")
  # Parallel runs write the same files as one thread, in the same metrics order.
  run_sim(0 out err --scenario nominal --scenario disturbance --duration 3 --jobs 1
          --out ${WORK}/one)
  run_sim(0 out err --scenario nominal --scenario disturbance --duration 3 --jobs 3
          --out ${WORK}/three)
  expect_same_folders(${WORK}/one ${WORK}/three)

elseif(CASE STREQUAL "unwritable")
  # A path under a regular file, and a folder that cannot be created: refused with exit 2 before
  # any simulation (no summary table), and nothing is written anywhere.
  file(WRITE ${WORK}/afile "keep me\n")
  run_sim(2 out err --scenario nominal --structure paper --out ${WORK}/afile/sub)
  if(NOT err MATCHES "output folder .*afile/sub cannot be created")
    fail("stderr does not explain the refusal:\n${err}")
  endif()
  if(NOT out STREQUAL "")
    fail("something ran before the refusal:\n${out}")
  endif()
  expect_files(${WORK} afile)
  file(READ ${WORK}/afile content)
  if(NOT content STREQUAL "keep me\n")
    fail("the regular file was modified")
  endif()
  run_sim(2 out err --scenario nominal --structure paper --out ${WORK}/afile)
  if(NOT err MATCHES "output folder .*afile cannot be created: Not a directory")
    fail("stderr does not explain the refusal:\n${err}")
  endif()
  run_sim(2 out err --scenario nominal --structure paper --out /proc/aug_no)
  if(NOT err MATCHES "output folder /proc/aug_no cannot be created")
    fail("stderr does not explain the refusal:\n${err}")
  endif()
  if(NOT out STREQUAL "" OR EXISTS /proc/aug_no)
    fail("aug_sim ran or wrote despite the unusable folder")
  endif()
  # A usage error is found before the output folder is even created.
  run_sim(2 out err --scenario no_such_scenario --out ${WORK}/never)
  if(EXISTS ${WORK}/never)
    fail("the output folder was created although the scenario was refused")
  endif()

elseif(CASE STREQUAL "rename_fails")
  # A trace whose final name is taken by a folder: the run fails (exit 1) with a message and
  # leaves no *.partial file behind.
  file(MAKE_DIRECTORY ${WORK}/out/nominal_stw.csv)
  run_sim(1 out err --scenario nominal --structure paper --pitch-reference step --out ${WORK}/out)
  if(NOT err MATCHES "nominal_stw.csv")
    fail("stderr does not name the file:\n${err}")
  endif()
  file(GLOB partial ${WORK}/out/*.partial ${WORK}/out/.*)
  if(partial)
    fail("leftover files: ${partial}")
  endif()
else()
  fail("unknown CASE")
endif()

# SPDX-License-Identifier: MIT
# cmake -DEXE=<harness> -DWORK=<dir> -DSEEDS=<globs> -DMAX_LEN=<n> -DSEED=<s>
#       (-DRUNS=<n> | -DSECONDS=<n>) -P RunFuzz.cmake
# Runs a libFuzzer harness built by tests/fuzz/Fuzz.cmake from a fresh copy of the seed corpus
# (what a previous run added is not reused, so a run depends on the seed and the sources only).
# SEED=1 and RUNS: deterministic, the same inputs every time. SEED=0 and SECONDS: randomly seeded
# exploration. A failing input is kept in WORK/artifacts/ and its path printed.
if(NOT EXISTS "${EXE}")
  message(FATAL_ERROR "no fuzz harness ${EXE}: build the target aug_fuzzers first")
endif()
file(REMOVE_RECURSE ${WORK}/corpus)
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${SEEDS})
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
if(DEFINED RUNS)
  set(budget -runs=${RUNS})
else()
  set(budget -max_total_time=${SECONDS})
endif()
# Without address-space randomisation where setarch can turn it off: libFuzzer steers mutations
# by the values programs compare, pointers among them.
find_program(SETARCH setarch)
set(no_aslr)
if(SETARCH)
  execute_process(COMMAND ${SETARCH} -R true RESULT_VARIABLE setarch_rc OUTPUT_QUIET ERROR_QUIET)
  if(setarch_rc EQUAL 0)
    set(no_aslr ${SETARCH} -R)
  endif()
endif()
execute_process(
  COMMAND ${no_aslr} ${EXE} -seed=${SEED} ${budget} -reload=0 -timeout=10 -rss_limit_mb=2048 -max_len=${MAX_LEN}
          -print_final_stats=1 -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
  WORKING_DIRECTORY ${WORK}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(LENGTH "${err}" n)
  if(n GREATER 6000)
    math(EXPR from "${n} - 6000")
    string(SUBSTRING "${err}" ${from} 6000 err)
  endif()
  message(FATAL_ERROR "the fuzzer found a failure (exit ${rc}; input in ${WORK}/artifacts):\n${err}")
endif()
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
string(REGEX MATCH "INFO: Seed: [0-9]+" seed_used "${err}")
string(REGEX MATCH "stat::new_units_added: *[0-9]+" added "${err}")
message("${EXE}: ${seed_used}; ${done}; ${added}")

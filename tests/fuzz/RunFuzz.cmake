# cmake -DSRC=<source dir> -DWORK=<scratch dir> -DSECONDS=<n> [-DHARNESS=<name>] -P RunFuzz.cmake
# Builds tests/fuzz/<HARNESS>.cpp with clang++ (libFuzzer + ASan + UBSan; toml++ and CLI11 are
# header-only, so the parsers are instrumented too) and fuzzes it for SECONDS seconds in
# WORK/<HARNESS>/. HARNESS (default fuzz_scenario) picks the seed corpus:
#   fuzz_scenario  the scenario reader: data/scenarios/*.toml, tests/apps/scenario_fixtures/*.toml
#   fuzz_cli       aug_sim's command line: tests/fuzz/cli_seeds/*
# Prints "FUZZ SKIPPED" (ctest SKIP_REGULAR_EXPRESSION) when clang++ or libFuzzer is missing. A
# crash input is kept in WORK/<HARNESS>/artifacts/.
if(NOT HARNESS)
  set(HARNESS fuzz_scenario)
endif()
if(HARNESS STREQUAL "fuzz_scenario")
  set(seed_globs ${SRC}/data/scenarios/*.toml ${SRC}/tests/apps/scenario_fixtures/*.toml)
  set(defines)
  set(max_len 65536)
elseif(HARNESS STREQUAL "fuzz_cli")
  set(seed_globs ${SRC}/tests/fuzz/cli_seeds/*)
  set(defines "-DAUG_FUZZ_SCENARIO=\"${SRC}/data/scenarios/nominal.toml\"")
  set(max_len 4096)
else()
  message(FATAL_ERROR "unknown HARNESS '${HARNESS}' (fuzz_scenario or fuzz_cli)")
endif()
find_program(CLANGXX NAMES clang++-14 clang++)
if(NOT CLANGXX)
  message("FUZZ SKIPPED: clang++ not found (scripts/install-deps.sh --fuzz)")
  return()
endif()
set(dir ${WORK}/${HARNESS})
file(MAKE_DIRECTORY ${dir}/corpus ${dir}/artifacts)
file(GLOB seeds ${seed_globs})
file(COPY ${seeds} DESTINATION ${dir}/corpus)
set(exe ${dir}/${HARNESS})
execute_process(
  COMMAND ${CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -DTOML_HEADER_ONLY=1 ${defines} -I${SRC}/include
          -isystem /usr/include/eigen3 ${SRC}/tests/fuzz/${HARNESS}.cpp -o ${exe}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  if(err MATCHES "libclang_rt.fuzzer|cannot find|unsupported option '-fsanitize=fuzzer")
    message("FUZZ SKIPPED: libFuzzer not available (${err})")
    return()
  endif()
  message(FATAL_ERROR "building the fuzzer failed:\n${err}")
endif()
execute_process(
  COMMAND ${exe} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=${max_len}
          -artifact_prefix=${dir}/artifacts/ ${dir}/corpus
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  string(LENGTH "${err}" n)
  if(n GREATER 6000)
    math(EXPR from "${n} - 6000")
    string(SUBSTRING "${err}" ${from} 6000 err)
  endif()
  message(FATAL_ERROR "the fuzzer found a failure (exit ${rc}; input in ${dir}/artifacts):\n${err}")
endif()
string(REGEX MATCH "Done [0-9]+ runs[^\n]*" done "${err}")
message("${HARNESS}: ${done}")

# cmake -DSRC=<source dir> -DWORK=<scratch dir> -DSECONDS=<n> -P RunFuzz.cmake
# Builds tests/fuzz/fuzz_scenario.cpp with clang++ (libFuzzer + ASan + UBSan, toml++ header-only so
# the parser is instrumented too) and fuzzes the scenario reader for SECONDS seconds, seeded with
# data/scenarios/*.toml and tests/apps/scenario_fixtures/*.toml. Prints "FUZZ SKIPPED" (ctest
# SKIP_REGULAR_EXPRESSION) when clang++ or libFuzzer is missing. A crash input is kept in WORK.
find_program(CLANGXX NAMES clang++-14 clang++)
if(NOT CLANGXX)
  message("FUZZ SKIPPED: clang++ not found (scripts/install-deps.sh --fuzz)")
  return()
endif()
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${SRC}/data/scenarios/*.toml ${SRC}/tests/apps/scenario_fixtures/*.toml)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
set(exe ${WORK}/fuzz_scenario)
execute_process(
  COMMAND ${CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
          -fno-sanitize-recover=undefined -DTOML_HEADER_ONLY=1 -I${SRC}/include
          -isystem /usr/include/eigen3 ${SRC}/tests/fuzz/fuzz_scenario.cpp -o ${exe}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  if(err MATCHES "libclang_rt.fuzzer|cannot find|unsupported option '-fsanitize=fuzzer")
    message("FUZZ SKIPPED: libFuzzer not available (${err})")
    return()
  endif()
  message(FATAL_ERROR "building the fuzzer failed:\n${err}")
endif()
execute_process(
  COMMAND ${exe} -max_total_time=${SECONDS} -timeout=10 -rss_limit_mb=2048 -max_len=65536
          -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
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
message("fuzz_scenario: ${done}")

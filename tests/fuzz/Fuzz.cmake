# SPDX-License-Identifier: MIT
# The libFuzzer harnesses (tests/fuzz/*.cpp), built with clang++ -fsanitize=fuzzer,address,undefined
# (toml++ and CLI11 are header-only, so the parsers are instrumented too) as part of the build
# (target aug_fuzzers), and two kinds of test:
#   label `fuzz`     deterministic: a fixed seed and a fixed number of inputs from the shipped
#                    corpus, so one commit passes or fails every time (scripts/test.sh runs these);
#   label `explore`  open-ended, randomly seeded, for AUG_FUZZ_EXPLORE_SECONDS each; registered only
#                    when that is > 0 (scripts/fuzz.sh). A find is kept in build/fuzz/<harness>.run/
#                    artifacts/ and becomes a fixture (docs/development.md "Fuzzing").
# Without clang++ or libFuzzer the `fuzz` tests are registered to report it and are skipped.
set(AUG_FUZZ_RUNS 40000 CACHE STRING "inputs per deterministic fuzz test (label fuzz)")
set(AUG_FUZZ_EXPLORE_SECONDS 0 CACHE STRING
    "seconds per randomly seeded fuzz test (label explore); 0: not registered")

set(fuzz_dir ${CMAKE_BINARY_DIR}/fuzz)
find_program(AUG_CLANGXX NAMES clang++-14 clang++)
set(fuzz_missing "")
if(NOT AUG_CLANGXX)
  set(fuzz_missing "clang++ not found (scripts/install-deps.sh --fuzz)")
else()
  # libFuzzer's runtime is a separate package (libclang-rt-14-dev): try a one-line harness.
  file(WRITE ${fuzz_dir}/probe.cpp
       "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput("
       "const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${AUG_CLANGXX} -fsanitize=fuzzer ${fuzz_dir}/probe.cpp -o
                          ${fuzz_dir}/probe RESULT_VARIABLE probe_rc ERROR_VARIABLE probe_err)
  if(NOT probe_rc EQUAL 0)
    set(fuzz_missing "libFuzzer not available (scripts/install-deps.sh --fuzz): ${probe_err}")
  endif()
endif()

# (harness, test name, seed corpus globs, max input length, extra defines, the reader's source)
set(fuzz_harnesses fuzz_scenario fuzz_cli)
set(fuzz_scenario_test scenario_reader)
set(fuzz_scenario_seeds "${PROJECT_SOURCE_DIR}/data/scenarios/*.toml"
                        "${PROJECT_SOURCE_DIR}/tests/apps/scenario_fixtures/*.toml")
set(fuzz_scenario_max_len 65536)
set(fuzz_scenario_defines "")
set(fuzz_scenario_sources "${PROJECT_SOURCE_DIR}/apps/scenario_file.cpp")
set(fuzz_cli_test cli_parser)
set(fuzz_cli_seeds "${PROJECT_SOURCE_DIR}/tests/fuzz/cli_seeds/*")
set(fuzz_cli_max_len 4096)
set(fuzz_cli_defines "-DAUG_FUZZ_SCENARIO=\"${PROJECT_SOURCE_DIR}/data/scenarios/nominal.toml\"")
set(fuzz_cli_sources "${PROJECT_SOURCE_DIR}/apps/scenario_file.cpp")

if(fuzz_missing)
  message(STATUS "aug: fuzz tests skipped: ${fuzz_missing}")
  foreach(h ${fuzz_harnesses})
    add_test(NAME fuzz_${${h}_test} COMMAND ${CMAKE_COMMAND} -E echo "FUZZ SKIPPED: ${fuzz_missing}")
    set_tests_properties(fuzz_${${h}_test} PROPERTIES LABELS fuzz
                                                      SKIP_REGULAR_EXPRESSION "FUZZ SKIPPED")
  endforeach()
  return()
endif()

# With two sources the depfile is the harness's (the last compiled), so the reader's own headers
# are listed.
file(GLOB fuzz_reader_headers ${PROJECT_SOURCE_DIR}/apps/scenario/*.hpp
     ${PROJECT_SOURCE_DIR}/apps/scenario_*.hpp ${PROJECT_SOURCE_DIR}/apps/toml_section.hpp)
set(fuzz_exes "")
foreach(h ${fuzz_harnesses})
  set(exe ${fuzz_dir}/${h})
  add_custom_command(
    OUTPUT ${exe}
    COMMAND ${AUG_CLANGXX} -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -DTOML_HEADER_ONLY=1 ${${h}_defines}
            -I${PROJECT_SOURCE_DIR}/include -isystem ${EIGEN3_INCLUDE_DIR}
            -I${PROJECT_SOURCE_DIR}/apps ${${h}_sources} ${PROJECT_SOURCE_DIR}/tests/fuzz/${h}.cpp
            -o ${exe} -MD -MT ${exe} -MF ${exe}.d
    DEPFILE ${exe}.d
    DEPENDS ${PROJECT_SOURCE_DIR}/tests/fuzz/${h}.cpp ${${h}_sources} ${fuzz_reader_headers}
    COMMENT "Building the libFuzzer harness ${h} (clang++, ASan + UBSan)"
    VERBATIM)
  list(APPEND fuzz_exes ${exe})
  set(run -DEXE=${exe} -DWORK=${fuzz_dir}/${h}.run "-DSEEDS=${${h}_seeds}" -DMAX_LEN=${${h}_max_len})
  add_test(NAME fuzz_${${h}_test}
           COMMAND ${CMAKE_COMMAND} ${run} -DRUNS=${AUG_FUZZ_RUNS} -DSEED=1
                   -P ${PROJECT_SOURCE_DIR}/tests/fuzz/RunFuzz.cmake)
  set_tests_properties(fuzz_${${h}_test} PROPERTIES LABELS fuzz TIMEOUT 900)
  if(AUG_FUZZ_EXPLORE_SECONDS GREATER 0)
    add_test(NAME explore_${${h}_test}
             COMMAND ${CMAKE_COMMAND} ${run} -DSECONDS=${AUG_FUZZ_EXPLORE_SECONDS} -DSEED=0
                     -P ${PROJECT_SOURCE_DIR}/tests/fuzz/RunFuzz.cmake)
    math(EXPR explore_timeout "${AUG_FUZZ_EXPLORE_SECONDS} + 600")
    set_tests_properties(explore_${${h}_test} PROPERTIES LABELS explore
                                                         TIMEOUT ${explore_timeout})
  endif()
endforeach()
add_custom_target(aug_fuzzers ALL DEPENDS ${fuzz_exes})

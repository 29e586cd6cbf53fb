# SPDX-License-Identifier: MIT
find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main, compiled once and shared by every test executable.
add_library(aug_catch_main OBJECT catch_main.cpp)
target_link_libraries(aug_catch_main PUBLIC Catch2::Catch2 aug_project_options)
# Catch2's runner (not the code under test) at -O1: half the compile time of -O3 (30 s of CPU),
# and the run time of the suite is in the tests' own translation units.
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O1)
# Nor is it sanitized: the runtime still checks every test's code and heap, and the runner
# compiles in half the time (34 -> 16 s with clang++ 14).
if(AUG_SANITIZE)
  set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS "-O1;-fno-sanitize=all")
endif()

# One precompiled header built once per build and reused by every test executable: compile
# options must match, hence the same link interface. Catch2, Eigen and the library headers most
# tests include, with the templates those headers instantiate (clang's
# -fpch-instantiate-templates, which CMake passes): 3-4 s less per test file (2026-12-24, clang++
# 14, Release: test_mission 4.2 -> 1.5 s, test_cascade_compensation 21.3 -> 16.8 s). The headers
# in it are system headers to the tests, so their warnings are the apps' and the firmware's to
# report. A source that configures Eigen or Catch2 with a #define (EIGEN_RUNTIME_NO_MALLOC in the
# no-alloc tests) must see those headers after its #define, so it is compiled without the header.
add_library(aug_test_pch OBJECT pch.cpp)
target_link_libraries(aug_test_pch PRIVATE aug::aug Catch2::Catch2 aug_project_options)
target_precompile_headers(
  aug_test_pch PRIVATE <catch2/catch.hpp> <Eigen/Dense> <aug/control/cascade_controller.hpp>
  <aug/control/single_loop_controller.hpp> <aug/estimation/glider_ekf.hpp> <aug/model/glider.hpp>
  <aug/model/trim.hpp> <aug/scenario/run_outcome.hpp> <aug/scenario/scenario.hpp>
  <aug/sim/closed_loop.hpp>)

# The sanitizer suite: what scripts/test.sh builds and runs a second time under ASan+UBSan (target
# aug_sanitizer_suite, ctest label `sanitize`). It compiles every library header and the scenario
# reader (tests/sanitizer_coverage.py checks that) at less than half the whole suite's compile
# cost; every test still runs in the Release pass (docs/development.md "Test suite run time").
# AUG_SANITIZER_PROGRAMS: the apps whose command-line tests are in it.
set(AUG_SANITIZER_PROGRAMS aug_sim aug_trim)
set_property(GLOBAL PROPERTY aug_sanitizer_targets "")

# aug_add_catch_test(<name> <sources...> [SANITIZE] [UNITY] [LIBS <targets...>])
# SANITIZE: part of the sanitizer suite.
# UNITY: the sources compiled as one translation unit, for files that instantiate the same
# templates (each file's code in its own namespace, so their helpers do not clash).
function(aug_add_catch_test name)
  cmake_parse_arguments(ARG "SANITIZE;UNITY" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} $<TARGET_OBJECTS:aug_catch_main>)
  target_link_libraries(${name} PRIVATE aug::aug Catch2::Catch2 aug_project_options ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE AUG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_precompile_headers(${name} REUSE_FROM aug_test_pch)
  if(ARG_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  foreach(src ${ARG_UNPARSED_ARGUMENTS})
    get_filename_component(path ${src} ABSOLUTE)
    file(STRINGS ${path} configures REGEX "^#define (EIGEN|CATCH)_")
    if(configures)
      set_source_files_properties(${src} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
  if(ARG_SANITIZE)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES LABELS sanitize)
    set_property(GLOBAL APPEND PROPERTY aug_sanitizer_targets ${name})
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: ")
  endif()
endfunction()

# The Python-driven tests run with the interpreter CMake finds (-DPython3_EXECUTABLE=... picks
# another). Without one they are still registered, and fail saying so, rather than vanishing.
# Unless told, the first python3 (on PATH, then the system's) that has the packages the tests
# import: a pyenv or virtualenv python3 ahead on PATH often lacks Debian's python3-matplotlib.
if(NOT Python3_EXECUTABLE)
  find_program(AUG_PYTHON3_ON_PATH NAMES python3)
  foreach(candidate ${AUG_PYTHON3_ON_PATH} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND ${candidate} -c "import matplotlib, numpy"
                      RESULT_VARIABLE candidate_rc OUTPUT_QUIET ERROR_QUIET)
      if(candidate_rc EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "python3 of the Python-driven tests")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # The figure tools' tests and apps_calibrate_field also need matplotlib and numpy.
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib, numpy"
                  RESULT_VARIABLE aug_python_plots OUTPUT_QUIET ERROR_QUIET)
  if(NOT aug_python_plots EQUAL 0)
    message(WARNING "${Python3_EXECUTABLE} has no matplotlib/numpy: tools_plot_* and "
                    "apps_calibrate_field will fail (scripts/install-deps.sh --plots installs "
                    "python3-matplotlib; -DPython3_EXECUTABLE=... picks another interpreter)")
  endif()
else()
  message(WARNING "python3 not found: the Python-driven tests will fail until it is installed "
                  "(scripts/install-deps.sh)")
endif()

# aug_add_python_test(<name> <script> [args...]): ctest runs `python3 <script> <args...>`.
function(aug_add_python_test name script)
  if(Python3_Interpreter_FOUND)
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${script} ${ARGN})
  else()
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
                                  "python3 not found: install python3 (scripts/install-deps.sh)")
    set_tests_properties(${name} PROPERTIES FAIL_REGULAR_EXPRESSION "python3 not found")
  endif()
endfunction()

foreach(layer model control estimation sim apps tools package embedded capi cost)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# The sanitizer suite's executables and the programs its command-line tests run; the check that it
# compiles every library header and every reader header (scripts/test.sh runs it first).
get_property(aug_sanitizer_targets GLOBAL PROPERTY aug_sanitizer_targets)
set(aug_sanitizer_sources "")
foreach(t ${aug_sanitizer_targets} ${AUG_SANITIZER_PROGRAMS} aug_scenario_run aug_scenario_reader)
  if(TARGET ${t})
    get_target_property(srcs ${t} SOURCES)
    get_target_property(dir ${t} SOURCE_DIR)
    foreach(src ${srcs})
      if(NOT src MATCHES "^\\$<")
        get_filename_component(path ${src} ABSOLUTE BASE_DIR ${dir})
        list(APPEND aug_sanitizer_sources ${path})
      endif()
    endforeach()
  endif()
endforeach()
set(aug_sanitizer_programs "")
foreach(t ${AUG_SANITIZER_PROGRAMS})
  if(TARGET ${t})
    list(APPEND aug_sanitizer_programs ${t})
  endif()
endforeach()
add_custom_target(aug_sanitizer_suite DEPENDS ${aug_sanitizer_targets} ${aug_sanitizer_programs})
if(Python3_Interpreter_FOUND)
  string(REPLACE ";" "," sources_arg "${aug_sanitizer_sources}")
  add_test(NAME sanitizer_suite_coverage
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_coverage.py
                   ${PROJECT_SOURCE_DIR} ${sources_arg})
endif()

# Style is checked, not discussed: every C++ file must be as clang-format 14 writes it.
find_program(AUG_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(AUG_CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${AUG_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/FormatCheck.cmake)
endif()

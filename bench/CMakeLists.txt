# SPDX-License-Identifier: MIT
# Google Benchmark programs (option AUG_BUILD_BENCHMARKS; Debian: libbenchmark-dev).
# scripts/bench.sh configures a Release build in build-bench, runs them and prints a table.
find_package(benchmark REQUIRED)

# The library's inner loops: plant derivative, controller updates, one RK4 step (Eigen + std only).
add_executable(aug_bench_kernels bench_kernels.cpp)
target_link_libraries(aug_bench_kernels PRIVATE aug::aug benchmark::benchmark
                                                aug_project_options)

# Whole 60 s scenarios (data/scenarios/nominal.toml) through sim::simulate, without I/O, plus the
# post-processing aug_sim does per run (metrics, CSV text).
# These read scenario files: the reader library of apps/ (aug_scenario_reader).
if(TARGET aug_scenario_reader)
  add_executable(aug_bench_sim bench_sim.cpp)
  target_include_directories(aug_bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(aug_bench_sim PRIVATE aug::aug aug::cvode aug_scenario_reader
                                              benchmark::benchmark aug_project_options)
  target_compile_definitions(aug_bench_sim
                             PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()

# The CVODE settings sweep of docs/benchmarks.md (plain timers, interleaved repetitions).
if(TARGET aug_scenario_reader)
  add_executable(aug_bench_cvode_settings bench_cvode_settings.cpp)
  target_include_directories(aug_bench_cvode_settings PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(aug_bench_cvode_settings PRIVATE aug::aug aug::cvode aug_scenario_reader
                                                         aug_project_options)
  target_compile_definitions(aug_bench_cvode_settings
                             PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()

# The speed-of-light loop (bench.sh: in-process and whole-process ratios against it).
if(TARGET aug_scenario_reader)
  add_executable(aug_bench_speed_of_light bench_speed_of_light.cpp)
  target_include_directories(aug_bench_speed_of_light PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(aug_bench_speed_of_light PRIVATE aug::aug aug::cvode aug_scenario_reader
                                                         aug_project_options)
  target_compile_definitions(aug_bench_speed_of_light
                             PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()

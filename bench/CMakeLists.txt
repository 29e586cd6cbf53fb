# Google Benchmark programs (option AUG_BUILD_BENCHMARKS; Debian: libbenchmark-dev).
# scripts/bench.sh configures a Release build in build-bench, runs them and prints a table.
find_package(benchmark REQUIRED)

# The library's inner loops: plant derivative, controller updates, one RK4 step (Eigen + std only).
add_executable(aug_bench_kernels bench_kernels.cpp)
target_link_libraries(aug_bench_kernels PRIVATE aug::aug benchmark::benchmark
                                                aug_project_options)

# Whole 60 s scenarios (data/scenarios/nominal.toml) through sim::simulate, without I/O, plus the
# post-processing aug_sim does per run (metrics, CSV text).
if(TARGET aug::cvode)
  find_package(tomlplusplus REQUIRED)
  add_executable(aug_bench_sim bench_sim.cpp)
  target_include_directories(aug_bench_sim PRIVATE ${PROJECT_SOURCE_DIR}/apps)
  target_link_libraries(aug_bench_sim PRIVATE aug::aug aug::cvode tomlplusplus::tomlplusplus
                                              benchmark::benchmark aug_project_options)
  target_compile_definitions(aug_bench_sim
                             PRIVATE AUG_SOURCE_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/data/scenarios")
endif()

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Build and run the benchmarks of bench/ in a Release build (build-bench), time aug_sim end to end,
# and print one table with the targets.
# Usage: scripts/bench.sh [--repetitions N] [--runs N] [--filter REGEX]
#   --repetitions N  repetitions of each Google Benchmark (default 5; median, mean, stddev, cv)
#   --runs N         timed aug_sim runs (default 20)
#   --filter REGEX   only the benchmarks matching REGEX (and skip the end-to-end timing)
# Results (JSON) go to build-bench/bench-results/. Best run on a quiet machine: 2 cores here.
set -euo pipefail
cd "$(dirname "$0")/.."

reps=5
runs=20
filter=""
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) reps=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --filter) filter=$2; shift 2 ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "bench.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done

# libbenchmark-dev (and hyperfine) via apt-get, only when missing
bash scripts/install-deps.sh --bench

build=build-bench
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DAUG_BUILD_BENCHMARKS=ON -DAUG_BUILD_TESTS=OFF \
  >/dev/null
cmake --build "$build" -j2 --target aug_bench_kernels aug_bench_sim aug_sim aug_mc \
  aug_bench_speed_of_light aug_bench_cvode_settings
results="$build/bench-results"
mkdir -p "$results"
rm -f "$results"/*.json

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
common=(--benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true
        --benchmark_out_format=json)
[ -n "$filter" ] && common+=(--benchmark_filter="$filter")
"$build/bench/aug_bench_kernels" "${common[@]}" --benchmark_out="$results/kernels.json"
"$build/bench/aug_bench_sim" "${common[@]}" --benchmark_out="$results/sim.json"
if [ -z "$filter" ]; then
  bench/run_aug_sim.sh "$build/apps/aug_sim" "$runs" "$results/aug_sim.json"
  # aug_mc: 1000 draws x 2 controllers of the Monte Carlo manoeuvre (60 s, Ts = 1 ms), no
  # traces, on 2 threads; target <= 60 s wall on 2 cores (CPU time / 2 is the idle-machine wall).
  mc_out=$(mktemp -d)
  TIMEFORMAT='%R s wall, %U s user CPU'
  mc_time=$( { time "$build/apps/aug_mc" --scenario data/mc/robustness.toml --draws 1000 --seed 1 \
    --controller stw --controller vgstw --jobs 2 --out "$mc_out" >/dev/null; } 2>&1 )
  echo "aug_mc 1000 draws x 2 controllers: $mc_time (target <= 60 s wall on 2 cores)"
  rm -rf "$mc_out"
  echo
  echo "== speed of light (docs/benchmarks.md)"
  "$build/bench/aug_bench_speed_of_light" 11 | tee "$results/speed_of_light.txt"
  bench/process_ratio.sh "$build/apps/aug_sim" "$build/bench/aug_bench_speed_of_light" "$runs" |
    tee -a "$results/speed_of_light.txt"
  echo
  echo "== CVODE settings against RK4 (docs/benchmarks.md)"
  "$build/bench/aug_bench_cvode_settings" "$reps" | tee "$results/cvode_settings.md"
  # The 6-hour mission: wall time, peak memory, streamed thinned trace.
  bench/run_mission.sh "$build/apps/aug_sim" 1000 | tee "$results/mission.txt"
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo
python3 bench/report.py "$results"

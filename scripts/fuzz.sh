#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Open-ended, randomly seeded fuzzing of the scenario reader and aug_sim's command line (the
# ctest label `explore`; the test command runs only the deterministic label `fuzz`).
# Usage: scripts/fuzz.sh [SECONDS] [scenario|cli|all]     (default: 600 all)
# Finds are kept in build-fuzz/fuzz/<harness>.run/artifacts/ (docs/development.md "Fuzzing").
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
which=${2:-all}
case "$seconds" in '' | *[!0-9]* | 0)
  echo "fuzz.sh: SECONDS must be a whole number > 0, got '$seconds'" >&2
  exit 2 ;;
esac
case "$which" in
  scenario) filter=explore_scenario_reader ;;
  cli) filter=explore_cli_parser ;;
  all) filter=explore_ ;;
  *) echo "fuzz.sh: the harness must be scenario, cli or all, got '$which'" >&2; exit 2 ;;
esac
bash scripts/install-deps.sh --fuzz
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DAUG_BUILD_TESTS=ON -DAUG_BUILD_APPS=ON \
  -DAUG_FUZZ_EXPLORE_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz --target aug_fuzzers -j"$(nproc 2>/dev/null || echo 2)"
log=build-fuzz/fuzz/explore.log
mkdir -p build-fuzz/fuzz
rc=0
ctest --test-dir build-fuzz -L explore -R "$filter" --output-on-failure -V -j2 >"$log" 2>&1 || rc=$?
grep -E 'Seed:|Done [0-9]|Passed|Failed|fuzzer found' "$log" || true
if [ "$rc" -ne 0 ]; then
  echo "fuzz.sh: a failure was found (log $log; inputs in build-fuzz/fuzz/*.run/artifacts/)" >&2
  exit 1
fi

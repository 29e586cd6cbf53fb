#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up and run the test suite: install missing packages, build, run every test (Release), then
# build and run the sanitizer suite under AddressSanitizer + UndefinedBehaviorSanitizer.
# Usage: scripts/test.sh [--no-sanitize]
# Prints the wall time of each phase at the end (docs/development.md "Test suite run time").
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0
jobs=$(nproc 2>/dev/null || echo 2)

phases=()
t0=$(date +%s)
lap() {  # lap <phase>: the seconds since the previous lap
  local now
  now=$(date +%s)
  phases+=("$1 $((now - t0)) s")
  t0=$now
}

bash scripts/install-deps.sh --plots --embedded --fuzz
lap install-deps

# clang++ (installed above, for the fuzzers) compiles this code base in less than half of GCC 12's
# time; GCC still builds the apps in scripts/run.sh and the firmware of the embedded tests.
compiler=()
if command -v clang++ >/dev/null 2>&1 && command -v clang >/dev/null 2>&1; then
  compiler=(-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)
else
  echo "test.sh: clang++ not found: building with the default compiler (about twice as long)"
fi

# Ninja schedules the two cores better than make (a minute less on the Release build); a build
# folder keeps the generator it was made with.
generator() {  # generator <build dir>: -G for a new folder
  if [ ! -f "$1/CMakeCache.txt" ] && command -v ninja >/dev/null 2>&1; then echo "-GNinja"; fi
}

cmake -S . -B build-test $(generator build-test) "${compiler[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DAUG_BUILD_TESTS=ON -DAUG_BUILD_APPS=ON -DAUG_SANITIZE=OFF
cmake --build build-test -j"$jobs"
lap "release build"
ctest --test-dir build-test --output-on-failure -j"$jobs"
lap "release ctest"

if [ "$sanitize" -eq 1 ]; then
  # The sanitizer suite (tests/CMakeLists.txt): the executables that compile every library header
  # and the scenario reader, its long missions shortened (tests/support/sanitizer.hpp); every
  # test ran whole in the Release pass above. -O1 with line tables only: what the reports print.
  cmake -S . -B build-asan $(generator build-asan) "${compiler[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUG_SANITIZE=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
  cmake --build build-asan -j"$jobs" --target aug_sanitizer_suite
  lap "asan build"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -L sanitize
  lap "asan ctest"
fi
echo "test.sh: wall time per phase (nproc $jobs, load average now $(cut -d' ' -f1-3 /proc/loadavg)):"
printf '  %s\n' "${phases[@]}"

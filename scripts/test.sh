#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set up and run the whole test suite: install missing packages, build, ctest (Release), then the
# same suite again under AddressSanitizer + UndefinedBehaviorSanitizer.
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

# build/ with exactly the options of scripts/run.sh (its Release build plus the tests, both on by
# default), so that after run.sh nothing it built (aug_sim, aug_trim) is compiled again.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DAUG_BUILD_TESTS=ON -DAUG_BUILD_APPS=ON -DAUG_SANITIZE=OFF
cmake --build build -j"$jobs"
lap "release build"
ctest --test-dir build --output-on-failure -j"$jobs"
lap "release ctest"

if [ "$sanitize" -eq 1 ]; then
  # -O2 as RelWithDebInfo, but -g1 (line tables and function names: all that the sanitizers'
  # reports print) instead of -g: full debug info of the heavily templated tests made this build
  # six times the Release one (docs/development.md "Test suite run time").
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUG_SANITIZE=ON \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
  cmake --build build-asan -j"$jobs"
  lap "asan build"
  # Not repeated under the sanitizers: what builds nothing with them (format_check, the Python
  # figure tools' tests, label tools), the install/consume and cross builds, and the fuzzer
  # (already ASan+UBSan, clang's).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -E 'format_check|package_|embedded_' \
      -LE 'fuzz|tools'
  lap "asan ctest"
fi
echo "test.sh: wall time per phase (nproc $jobs, load average now $(cut -d' ' -f1-3 /proc/loadavg)):"
printf '  %s\n' "${phases[@]}"

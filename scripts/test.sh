#!/usr/bin/env bash
# Set up and run the whole test suite: install missing packages, build, ctest (Release), then the
# same suite again under AddressSanitizer + UndefinedBehaviorSanitizer.
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
sanitize=1
[ "${1:-}" = "--no-sanitize" ] && sanitize=0
jobs=$(nproc 2>/dev/null || echo 2)

bash scripts/install-deps.sh --plots --embedded --fuzz

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DAUG_BUILD_TESTS=ON -DAUG_BUILD_APPS=ON -DAUG_SANITIZE=OFF
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "$sanitize" -eq 1 ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUG_SANITIZE=ON
  cmake --build build-asan -j"$jobs"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -E 'format_check|package_|embedded_' -LE fuzz
fi

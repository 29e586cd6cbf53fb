#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Whole-process targets (docs/benchmarks.md "Speed of light"):
#  1. `aug_sim --scenario nominal --controller stw --thin 1000` against the process of the
#     speed-of-light loop (`aug_bench_speed_of_light --process`, same 60 s, every 1000th row
#     written): medians of RUNS interleaved runs, their ratio (target <= 2);
#  2. peak RSS (GNU time's %M) of a thinned aug_sim run at --duration 600 against --duration 60
#     (target <= 1.2): density_ramp (nominal surfaces after 176 s; density_ramp flies 600 s).
# Usage: bench/process_ratio.sh AUG_SIM SPEED_OF_LIGHT [RUNS (default 21)]
set -euo pipefail
aug_sim=$1
sol=$2
runs=${3:-21}
for x in "$aug_sim" "$sol"; do
  [ -x "$x" ] || { echo "process_ratio.sh: $x is not an executable (build it first)" >&2; exit 2; }
done
out=$(mktemp -d "${TMPDIR:-/tmp}/aug_process_ratio.XXXXXX")
trap 'rm -rf "$out"' EXIT
sim=("$aug_sim" --scenario nominal --controller stw --thin 1000 --jobs 1 --out "$out")
"${sim[@]}" >/dev/null
"$sol" --process "$out/sol.csv"
ta=()
tb=()
for ((i = 0; i < runs; ++i)); do
  t0=$(date +%s%N)
  "${sim[@]}" >/dev/null
  t1=$(date +%s%N)
  "$sol" --process "$out/sol.csv"
  t2=$(date +%s%N)
  ta+=("$(((t1 - t0) / 1000))")
  tb+=("$(((t2 - t1) / 1000))")
done
rss() { /usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1; }
if [ -x /usr/bin/time ]; then
  long=("$aug_sim" --scenario density_ramp --controller stw --thin 1000 --jobs 1 --out "$out")
  r60=$(rss "${long[@]}" --duration 60)
  r600=$(rss "${long[@]}" --duration 600)
else
  r60=0
  r600=0
fi
python3 - "$runs" "$r60" "$r600" "${ta[@]}" "${tb[@]}" <<'PY'
import statistics, sys
n, r60, r600 = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
t = [int(x) / 1e3 for x in sys.argv[4:]]
a, b = statistics.median(t[:n]), statistics.median(t[n:])
print("whole process: aug_sim --scenario nominal --controller stw --thin 1000: %.1f ms; "
      "speed-of-light process: %.1f ms; ratio %.2f (target <= 2; medians of %d interleaved runs)"
      % (a, b, a / b, n))
if r60:
    print("peak RSS, aug_sim --scenario density_ramp --thin 1000: --duration 60: %d kB, --duration 600: %d kB, ratio %.2f "
          "(target <= 1.2)" % (r60, r600, r600 / r60))
else:
    print("peak RSS: /usr/bin/time (GNU time) missing, not measured")
PY

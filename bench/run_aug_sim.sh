#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end timing of aug_sim with all of its CSV output:
#   aug_sim --scenario nominal --out <tmp>   (both cascade controllers, 2 traces + metrics.csv)
# Usage: bench/run_aug_sim.sh [AUG_SIM] [RUNS] [JSON_OUT]
#   AUG_SIM   the executable (default ./build/apps/aug_sim)
#   RUNS      timed runs after one warm-up (default 20)
#   JSON_OUT  if given, hyperfine's JSON export (or the loop's own JSON) is written there
# Uses hyperfine when installed (apt-get install -y hyperfine), otherwise a loop with date +%s%N.
# Prints mean, standard deviation, min, median and max wall time in ms.
set -euo pipefail

aug_sim=${1:-./build/apps/aug_sim}
runs=${2:-20}
json=${3:-}
[ -x "$aug_sim" ] || { echo "run_aug_sim.sh: $aug_sim is not an executable (build it first)" >&2; exit 2; }
out=$(mktemp -d "${TMPDIR:-/tmp}/aug_sim_bench.XXXXXX")
trap 'rm -rf "$out"' EXIT
cmd=("$aug_sim" --scenario nominal --out "$out")

# one checked run: the command must succeed and write both traces
"${cmd[@]}" >/dev/null
for f in nominal_stw.csv nominal_vgstw.csv metrics.csv; do
  [ -s "$out/$f" ] || { echo "run_aug_sim.sh: $out/$f missing after a run" >&2; exit 1; }
done
bytes=$(cat "$out"/*.csv | wc -c)
echo "aug_sim --scenario nominal: writes $((bytes / 1000000)) MB of CSV per run"

if command -v hyperfine >/dev/null 2>&1; then
  tmpjson=$(mktemp "${TMPDIR:-/tmp}/aug_sim_bench.XXXXXX.json")
  hyperfine --style basic --warmup 2 --runs "$runs" --export-json "$tmpjson" \
    "$(printf '%q ' "${cmd[@]}") >/dev/null"
  python3 - "$tmpjson" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))["results"][0]
t = sorted(x * 1e3 for x in r["times"])
print("aug_sim end to end (hyperfine, %d runs): mean %.1f ms, stddev %.1f ms, min %.1f, median %.1f, max %.1f"
      % (len(t), r["mean"] * 1e3, r["stddev"] * 1e3, t[0], r["median"] * 1e3, t[-1]))
PY
  if [ -n "$json" ]; then cp "$tmpjson" "$json"; fi
  rm -f "$tmpjson"
else
  times=()
  "${cmd[@]}" >/dev/null  # warm-up
  for ((i = 0; i < runs; ++i)); do
    t0=$(date +%s%N)
    "${cmd[@]}" >/dev/null
    t1=$(date +%s%N)
    times+=("$(((t1 - t0) / 1000))")  # us
  done
  python3 - "$json" "${times[@]}" <<'PY'
import json, statistics, sys
path, t = sys.argv[1], sorted(int(x) / 1e3 for x in sys.argv[2:])
sd = statistics.stdev(t) if len(t) > 1 else 0.0
print("aug_sim end to end (date loop, %d runs): mean %.1f ms, stddev %.1f ms, min %.1f, median %.1f, max %.1f"
      % (len(t), statistics.mean(t), sd, t[0], statistics.median(t), t[-1]))
if path:
    json.dump({"results": [{"times": [x / 1e3 for x in t], "mean": statistics.mean(t) / 1e3,
                            "stddev": sd / 1e3, "median": statistics.median(t) / 1e3}]},
              open(path, "w"))
PY
fi

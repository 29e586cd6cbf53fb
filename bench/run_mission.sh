#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The long-mission benchmark: a 6-hour mission (21.6 million samples at Ts = 1 ms)
# flown by one controller (vgstw) with a thinned trace streamed to disk, in two cascade set-ups:
# bench/mission_6h.toml (every loop at 1 ms, as the shipped sawtooth) and mission_6h_4hz.toml
# (the pitch and buoyancy loops at 0.25 s, the mass servo at 1 ms, as nominal_4hz). Prints the wall
# and CPU time, the peak resident memory and the trace's size; a 1-hour run of the same shows the
# memory does not grow with the duration.
# Usage: bench/run_mission.sh [AUG_SIM] [THIN]   (defaults ./build/apps/aug_sim, 1000)
set -euo pipefail
aug_sim=${1:-./build/apps/aug_sim}
thin=${2:-1000}
here=$(cd "$(dirname "$0")" && pwd)
[ -x "$aug_sim" ] || { echo "run_mission.sh: $aug_sim is not an executable (build it first)" >&2; exit 2; }
out=$(mktemp -d "${TMPDIR:-/tmp}/aug_mission_bench.XXXXXX")
trap 'rm -rf "$out"' EXIT
run() {  # run <scenario> <duration [s]>: prints "<wall s> <peak kB> <cpu s> <trace bytes> <yos>"
  rm -rf "$out/run"
  /usr/bin/time -f "%e %M %U" -o "$out/time" "$aug_sim" --scenario "$here/$1.toml" \
    --controller vgstw --jobs 1 --thin "$thin" --duration "$2" --out "$out/run" >/dev/null
  echo "$(cat "$out/time") $(stat -c %s "$out/run/$1_vgstw.csv") $(($(wc -l < "$out/run/yos.csv") - 1))"
}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg) (a loaded machine stretches the wall time)"
for sc in mission_6h mission_6h_4hz; do
  read -r wall rss cpu bytes yos < <(run "$sc" 21600)
  echo "$sc: 6 h at Ts = 1 ms, --thin $thin, vgstw: ${wall} s wall, ${cpu} s CPU, peak RSS ${rss} kB, trace $((bytes / 1000)) kB, $yos yos (target < 10 s wall)"
done
read -r wall rss cpu bytes yos < <(run mission_6h 3600)
echo "mission_6h: 1 h, same: ${wall} s wall, ${cpu} s CPU, peak RSS ${rss} kB (memory bounded: the same as 6 h), trace $((bytes / 1000)) kB"

#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The "autopilot at a glider's cycle" table (scripts/results.sh calls it): the cascades of
# data/scenarios/autopilot_cycle.toml (the sampled super-twisting outer loop with the 4 Hz gains,
# the LQI and the discrete super-twisting law designed for T, the operators' pilot law) with the outer loops at T = 0.25, 1 and 4 s.
# Usage: scripts/results_autopilot.sh AUG_SIM OUTDIR   (metrics into OUTDIR/T<T>/, Markdown to
# stdout; also written between the autopilot markers of docs/autopilot-rate.md and README.md)
set -euo pipefail
cd "$(dirname "$0")/.."
sim=$1
out=$2
for T in 0.25 1 4; do
  mkdir -p "$out/T$T"
  "$sim" --scenario data/scenarios/autopilot_cycle.toml --outer-sample-time "$T" \
    --thin 1000 --out "$out/T$T" >/dev/null || true
done
/usr/bin/python3 - "$out" <<'PY'
import csv, math, os, sys
deg = 180 / math.pi
out = sys.argv[1]
Ts = ["0.25", "1", "4"]
order = ["lqi", "sliding", "stw", "vgstw", "pilot"]
runs = {}
for T in Ts:
    for r in csv.DictReader(open(os.path.join(out, "T" + T, "metrics.csv"))):
        runs[(T, r["controller"])] = r
def cell(r):
    ts, e = float(r["theta_settling_time"]), float(r["theta_sse"]) * deg
    settle = "never" if math.isnan(ts) else f"{ts:.2f} s"
    flag = "" if r["status"] == "ok" else ", `" + r["status"].split(":")[0] + "`"
    return f"{settle} / {e:.2g} deg{flag}"
lines = ["| T | " + " | ".join(order) + " |", "|---|" + "---|" * len(order)]
for T in Ts:
    lines.append(f"| {T} s | " + " | ".join(cell(runs[(T, c)]) for c in order) + " |")
table = "\n".join(lines)
print(table)
for p in ("docs/autopilot-rate.md", "README.md"):
    s = open(p).read()
    begin, end = "<!-- autopilot:begin (written by scripts/results_autopilot.sh) -->", "<!-- autopilot:end -->"
    if begin in s:
        a, b = s.index(begin) + len(begin), s.index(end)
        open(p, "w").write(s[:a] + "\n" + table + "\n" + s[b:])
PY

# The same laws under datasheet noise (data/scenarios/autopilot_noise.toml), seeds 1-5: the
# slowest settling, mean (worst) of the final-10-s error, battery travel after settling, pump
# switches and ballast pumped after the net buoyancy settled.
for seed in 1 2 3 4 5; do
  sed "s/^seed = 1$/seed = $seed/" data/scenarios/autopilot_noise.toml >"$out/autopilot_noise_s$seed.toml"
  for T in 0.25 1 4; do
    mkdir -p "$out/noise_T$T/s$seed"
    "$sim" --scenario "$out/autopilot_noise_s$seed.toml" --outer-sample-time "$T" \
      --thin 1000 --out "$out/noise_T$T/s$seed" >/dev/null || true
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, math, os, sys
deg = 180 / math.pi
out = sys.argv[1]
Ts = ["0.25", "1", "4"]
order = ["lqi", "sliding", "stw", "vgstw", "pilot"]
runs = {}
for T in Ts:
    for seed in range(1, 6):
        for r in csv.DictReader(open(os.path.join(out, "noise_T" + T, f"s{seed}", "metrics.csv"))):
            runs.setdefault((T, r["controller"]), []).append(r)
def stat(rs, key, scale):
    v = [float(r[key]) * scale for r in rs]
    v = [x for x in v if not math.isnan(x)]
    return f"{sum(v) / len(v):.2g} ({max(v):.2g})" if v else "-"
def cell(rs):
    ok = sum(r["status"] == "ok" for r in rs)
    settle = [float(r["theta_settling_time"]) for r in rs]
    s = "never" if any(math.isnan(x) for x in settle) else f"{max(settle):.1f} s"
    return (f"{s} / {stat(rs, 'theta_sse', deg)} deg / {stat(rs, 'mass_settled_travel_rate', 1e3)} mm/min / "
            f"{stat(rs, 'pump_switch_rate', 1)} /min / {stat(rs, 'ballast_pumped_rate', 1e3)} g/min, {ok}/5 ok")
lines = ["| T | " + " | ".join(order) + " |", "|---|" + "---|" * len(order)]
for T in Ts:
    lines.append(f"| {T} s | " + " | ".join(cell(runs[(T, c)]) for c in order) + " |")
table = "\n".join(lines)
print(table)
p = "docs/autopilot-rate.md"
s = open(p).read()
begin, end = "<!-- autopilot-noise:begin (written by scripts/results_autopilot.sh) -->", "<!-- autopilot-noise:end -->"
if begin in s:
    a, b = s.index(begin) + len(begin), s.index(end)
    open(p, "w").write(s[:a] + "\n" + table + "\n" + s[b:])
PY

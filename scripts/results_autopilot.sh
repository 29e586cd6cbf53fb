#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The "autopilot at a glider's cycle" tables (scripts/results.sh calls it), with the outer loops
# at T = 0.25, 1 and 4 s: the cascades of data/scenarios/autopilot_cycle.toml (the sampled
# super-twisting outer loop with the 4 Hz gains, the LQI and the discrete super-twisting law
# designed for T, the operators' pilot law), and the same under datasheet noise
# (data/scenarios/autopilot_noise.toml, seeds 1-5).
# Usage: scripts/results_autopilot.sh AUG_SIM OUTDIR   (metrics into OUTDIR/, Markdown to
# stdout; also written between the autopilot markers of docs/autopilot-rate.md and README.md)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/python.sh
sim=$1
out=$2
for T in 0.25 1 4; do
  mkdir -p "$out/T$T"
  "$sim" --scenario data/scenarios/autopilot_cycle.toml --outer-sample-time "$T" \
    --thin 1000 --out "$out/T$T" >/dev/null || true
done
# The noisy file as it is (the laws see the sensors) and with the EKF in the loop.
for seed in 1 2 3 4 5; do
  sed "s/^seed = 1$/seed = $seed/" data/scenarios/autopilot_noise.toml >"$out/autopilot_noise_s$seed.toml"
  sed "s/^seed = 1$/seed = $seed\nestimator = \"ekf\"/" data/scenarios/autopilot_noise.toml \
    >"$out/autopilot_noise_ekf_s$seed.toml"
  for T in 0.25 1 4; do
    for v in noise noise_ekf; do
      mkdir -p "$out/${v}_T$T/s$seed"
      "$sim" --scenario "$out/autopilot_${v}_s$seed.toml" --outer-sample-time "$T" \
        --thin 1000 --out "$out/${v}_T$T/s$seed" >/dev/null || true
    done
  done
done
"$PY" - "$out" <<'PY'
import csv, math, os, sys
deg = 180 / math.pi
out = sys.argv[1]
Ts = ["0.25", "1", "4"]
order = ["lqi", "sliding", "stw", "vgstw", "pilot"]

def runs_of(folders):
    """(T, controller) -> the metrics rows of every folder of T."""
    runs = {}
    for T in Ts:
        for folder in folders(T):
            for r in csv.DictReader(open(os.path.join(out, folder, "metrics.csv"))):
                runs.setdefault((T, r["controller"]), []).append(r)
    return runs

def table(runs, cell):
    lines = ["| T | " + " | ".join(order) + " |", "|---|" + "---|" * len(order)]
    for T in Ts:
        lines.append(f"| {T} s | " + " | ".join(cell(runs[(T, c)]) for c in order) + " |")
    return "\n".join(lines)

def write_between(paths, name, text):
    begin = f"<!-- {name}:begin (written by scripts/results_autopilot.sh) -->"
    end = f"<!-- {name}:end -->"
    for p in paths:
        s = open(p).read()
        if begin in s:
            a, b = s.index(begin) + len(begin), s.index(end)
            open(p, "w").write(s[:a] + "\n" + text + "\n" + s[b:])

# Noise-free: settling (entry into the 2 % band for good) / final-10-s error, the verdict.
def clean_cell(rs):
    r = rs[0]
    ts, e = float(r["theta_settling_time"]), float(r["theta_sse"]) * deg
    settle = "never" if math.isnan(ts) else f"{ts:.2f} s"
    flag = "" if r["status"] == "ok" else ", `" + r["status"].split(":")[0] + "`"
    return f"{settle} / {e:.2g} deg{flag}"

# Seeds 1-5: the slowest settling, then mean (worst) of the final-10-s error, the battery travel
# after settling, the pump switches and the ballast pumped after the net buoyancy settled.
def stat(rs, key, scale):
    v = [float(r[key]) * scale for r in rs]
    v = [x for x in v if not math.isnan(x)]
    return f"{sum(v) / len(v):.2g} ({max(v):.2g})" if v else "-"

def noise_cell(rs):
    ok = sum(r["status"] == "ok" for r in rs)
    settle = [float(r["theta_settling_time"]) for r in rs]
    s = "never" if any(math.isnan(x) for x in settle) else f"{max(settle):.1f} s"
    return (f"{s} / {stat(rs, 'theta_sse', deg)} deg / "
            f"{stat(rs, 'mass_settled_travel_rate', 1e3)} mm/min / "
            f"{stat(rs, 'pump_switch_rate', 1)} /min / {stat(rs, 'ballast_pumped_rate', 1e3)} g/min, "
            f"{ok}/5 ok")

clean = table(runs_of(lambda T: ["T" + T]), clean_cell)
noisy = table(runs_of(lambda T: [f"noise_T{T}/s{s}" for s in range(1, 6)]), noise_cell)
ekf = table(runs_of(lambda T: [f"noise_ekf_T{T}/s{s}" for s in range(1, 6)]), noise_cell)
print(clean)
print()
print("Under datasheet noise (data/scenarios/autopilot_noise.toml, seeds 1-5): the slowest settling /")
print("mean (worst) final-10-s error / battery travel after settling / pump switches and ballast")
print("pumped after the net buoyancy settled, and how many runs ended `ok`:")
print()
print(noisy)
print()
print("The same with the EKF in the loop (`[sensors] estimator = \"ekf\"`: the laws see its estimates):")
print()
print(ekf)
write_between(["docs/autopilot-rate.md", "README.md"], "autopilot", clean)
write_between(["docs/autopilot-rate.md"], "autopilot-noise", noisy)
write_between(["docs/autopilot-rate.md"], "autopilot-noise-ekf", ekf)
PY

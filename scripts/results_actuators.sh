#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The "Slocum-like actuators" section of docs/results.md (scripts/results.sh calls it): the
# paper's idealised actuators against the servo drives of docs/actuators.md, both algorithms.
# Usage: scripts/results_actuators.sh AUG_SIM OUTDIR   (traces into OUTDIR, Markdown to stdout)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/python.sh
sim=$1
out=$2
mkdir -p "$out"
# The Slocum manoeuvre with ideal actuators held to the same speeds and ranges (2.54 mm/s,
# +-25 mm, 32 cm^3/s): what the deadbands and the on/off drives change.
ideal="$out/slocum_manoeuvre_ideal.toml"
sed -e 's/^model = "servo" .*/model = "ideal"/' -e '/^mass_deadband\|^mass_backlash\|^pump_rate\|^pump_deadband/d' \
  -e 's/^u_b_max = 0.025 .*/u_b_max = 0.0328/' data/scenarios/slocum_manoeuvre.toml > "$ideal"
"$sim" --scenario nominal --scenario "$ideal" --scenario slocum_manoeuvre \
  --scenario slocum_manoeuvre_deep_pump --scenario slocum_density_ramp --thin 100 \
  --out "$out" >/dev/null || true
"$PY" - "$out/metrics.csv" <<'PY'
import csv, math, sys
deg = 180 / math.pi
def f(v, scale=1.0, fmt="{:.3g}"):
    x = float(v)
    return "-" if math.isnan(x) else fmt.format(x * scale)
what = {
    "nominal": "paper idealisation: 50 mm/s over +-0.1 m, 25 g/s (paper-scenario gains), 60 s",
    "slocum_manoeuvre_ideal": "ideal drives at a Slocum's limits: 2.54 mm/s, +-25 mm, 32 cm^3/s",
    "slocum_manoeuvre": "servo: 2.54 mm/s, +-25 mm, 1 mm deadband; pump 32 cm^3/s, 10 cm^3",
    "slocum_manoeuvre_deep_pump": "servo, deep pump 4 cm^3/s",
    "slocum_density_ramp": "servo, 4 cm^3/s; -25 deg dive, +1 kg/m^3 over 100 s, guidance 12.7 cm/s",
}
print("Targets: pitch and glide angle settled within 2x the rate-limited trim-to-trim move "
      "(battery 39.7 mm at 2.54 mm/s: 15.6 s; pump 92.4 cm^3: 2.9 s at 32, 23.1 s at 4 cm^3/s), "
      "then the battery moves <= 1 mm/min and the pump switches <= 1 /min. The mass and pump "
      "columns are measured from the pitch and net-buoyancy settling times to the end of the run "
      "(`mass_settled_travel_rate`, `pump_switch_rate`, docs/metrics.md); with ideal actuators u_b is "
      "the sliding-mode command, which reverses sign every other sample.")
print()
print("| scenario | actuators | ctrl | status | t_end [s] | theta settle [s] | xi settle [s] | theta sse [deg] | speed settle [s] | depth-rate settle [s] | mass after settling [mm/min] | pump switches [1/min] | min speed [m/s] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in csv.DictReader(open(sys.argv[1])):
    status = r["status"].replace("|", "\\|")
    print(f"| {r['scenario']} | {what.get(r['scenario'], '')} | {r['controller']} | {status} | "
          f"{f(r['t_end'], fmt='{:.0f}')} | {f(r['theta_settling_time'], fmt='{:.1f}')} | "
          f"{f(r['xi_settling_time'], fmt='{:.1f}')} | {f(r['theta_sse'], deg)} | "
          f"{f(r['speed_settling_time'], fmt='{:.1f}')} | {f(r['depth_rate_settling_time'], fmt='{:.1f}')} | "
          f"{f(r['mass_settled_travel_rate'], 1000)} | {f(r['pump_switch_rate'])} | {f(r['speed_min'])} |")
PY

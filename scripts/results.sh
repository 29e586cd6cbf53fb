#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Regenerate docs/results.md (metrics tables of both structures, RK4 and CVODE), the figures
# in docs/figures/ and the trace-column table of docs/aug_sim.md from fresh aug_sim runs.
# Usage: scripts/results.sh (after scripts/run.sh built)
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/python.sh
sim=./build/apps/aug_sim
[ -x "$sim" ] || { echo "results.sh: build first (bash scripts/run.sh)" >&2; exit 1; }
calibrate=./build/apps/aug_calibrate
[ -x "$calibrate" ] || { echo "results.sh: build aug_calibrate first" >&2; exit 1; }
# docs/aug_sim.md's table of trace columns, generated from the code (sim::Columns<TraceRow>);
# the ctest docs_trace_columns checks that the two agree.
columns=$("$sim" --list-columns)
"$PY" - "$columns" <<'PY'
import sys
p = "docs/aug_sim.md"
s = open(p).read()
begin, end = "<!-- trace-columns:begin -->", "<!-- trace-columns:end -->"
a, b = s.index(begin) + len(begin), s.index(end)
open(p, "w").write(s[:a] + "\n" + sys.argv[1] + "\n" + s[b:])
PY
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The paper's law on the paper's three scenarios (the other files carry no [controllers.*]).
paper=(--scenario nominal --scenario disturbance --scenario parameter_variation --structure paper)
# The single-manoeuvre scenarios (every shipped file without [mission]); the missions apart below.
single=()
for f in data/scenarios/*.toml; do
  n=$(basename "$f" .toml)
  grep -q "^\[mission\]" "$f" || single+=(--scenario "$n")
done
"$sim" --scenario sawtooth --scenario sawtooth_shear --scenario sawtooth_density --thin 100 \
  --out "$tmp/mission" >/dev/null || true
for i in rk4 cvode; do
  "$sim" "${single[@]}" --integrator "$i" --out "$tmp/cascade-$i" >/dev/null || true
  "$sim" "${paper[@]}" --pitch-reference step --integrator "$i" --out "$tmp/paper-$i" \
    >/dev/null || true
done
"$sim" "${paper[@]}" --out "$tmp/paper-shaped" >/dev/null || true
# Monte Carlo success rates, shipped vs tuned gains (aug_mc, aug_tune; a few minutes).
bash scripts/robustness.sh "$tmp/robustness.md" --figures figures/robustness >/dev/null
"$sim" "${paper[@]}" --pitch-reference step --continue-past-envelope \
  --out "$tmp/paper-continued" >/dev/null || true
table() {  # metrics.csv -> markdown, angles in degrees
  "$PY" - "$1" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
deg = 180 / math.pi
def f(v, scale=1.0, fmt="{:.3g}"):
    x = float(v)
    return "-" if math.isnan(x) else fmt.format(x * scale)
print("| scenario | ctrl | integrator | status | t_end [s] | theta settle [s] | theta sse [deg] | m_em settle [s] | s1 band [rad/s] | s_m band [m/s] | s2 band [kg] | mass travel [mm/min] | ballast pumped [g/min] | peak alpha [deg] | TV(w1) [m/s^2] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for r in rows:
    status = r['status'].replace('|', '\\|')
    print(f"| {r['scenario']} | {r['controller']} | {r['integrator']} | {status} | {f(r['t_end'], fmt='{:.2f}')} | "
          f"{f(r['theta_settling_time'], fmt='{:.2f}')} | {f(r['theta_sse'], deg)} | {f(r['m_em_settling_time'], fmt='{:.2f}')} | "
          f"{f(r['s1_band'])} | {f(r['s_m_band'])} | {f(r['s2_band'])} | {f(r['mass_travel_rate'], 1000)} | "
          f"{f(r['ballast_pumped_rate'], 1000)} | {f(r['alpha_peak'], deg)} | {f(r['w1_total_variation'])} |")
PY
}
mission_table() {  # yos.csv -> one row per (scenario, controller): the mission's totals
  "$PY" - "$1" "$2" <<'PY'
import csv, math, sys
yos = list(csv.DictReader(open(sys.argv[1])))
status = {(r["scenario"], r["controller"]): r["status"] for r in csv.DictReader(open(sys.argv[2]))}
print("| scenario | ctrl | status | yos (complete) | time [s] | distance over ground / through water [m] | E pump / drive / hotel [J] | energy per km [kJ/km] | max abs(xi error) after 60 s, dive / climb [deg] | overshoot bottom / top, mean [m] | mass travel [m] | ballast pumped [kg] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
keys = list(dict.fromkeys((r["scenario"], r["controller"]) for r in yos))
for k in keys:
    rs = [r for r in yos if (r["scenario"], r["controller"]) == k]
    s = lambda c: sum(float(r[c]) for r in rs)
    mx = lambda c: max(float(r[c]) for r in rs if not math.isnan(float(r[c])))
    def mean(c):
        v = [float(r[c]) for r in rs if not math.isnan(float(r[c]))]
        return sum(v) / len(v) if v else float("nan")
    dg, dw = s("distance_ground"), s("distance_water")
    e = s("E_total")
    st = status.get(k, "?").replace("|", "\\|")
    print(f"| {k[0]} | {k[1]} | {st} | {len(rs)} ({int(s('complete'))}) | {s('duration'):.0f} | {dg:.0f} / {dw:.0f} | "
          f"{s('E_pump'):.0f} / {s('E_drive'):.0f} / {s('E_hotel'):.0f} | {e / abs(dg):.2f} | "
          f"{mx('xi_error_dive_max'):.2f} / {mx('xi_error_climb_max'):.2f} | {mean('overshoot_bottom'):.2f} / {mean('overshoot_top'):.2f} | "
          f"{s('mass_travel'):.2f} | {s('ballast_pumped'):.3f} |")
# The verdict, from the numbers above: energy per km by controller and what the current does.
tot = {}
for k in keys:
    rs = [r for r in yos if (r["scenario"], r["controller"]) == k]
    tot[k] = (sum(float(r["E_total"]) for r in rs) / abs(sum(float(r["distance_ground"]) for r in rs)),
              sum(float(r["distance_ground"]) for r in rs), sum(float(r["E_pump"]) for r in rs))
print()
for sc in dict.fromkeys(k[0] for k in keys):
    per = {c: v for (s_, c), v in tot.items() if s_ == sc}
    lo, hi = min(per, key=lambda c: per[c][0]), max(per, key=lambda c: per[c][0])
    print(f"- {sc}: energy per km over ground from {per[lo][0]:.2f} kJ/km ({lo}) to {per[hi][0]:.2f} kJ/km ({hi}), "
          f"{100 * (per[hi][0] / per[lo][0] - 1):.1f} % apart; the pump is {100 * per[lo][2] / (per[lo][0] * per[lo][1]):.0f} % of {lo}'s energy.")
if ("sawtooth", "vgstw") in tot and ("sawtooth_shear", "vgstw") in tot:
    a, b = tot[("sawtooth", "vgstw")], tot[("sawtooth_shear", "vgstw")]
    print(f"- The sheared current (VGSTW): {b[1]:.0f} m over ground instead of {a[1]:.0f} m "
          f"({100 * (b[1] / a[1] - 1):+.1f} %), energy per km over ground {100 * (b[0] / a[0] - 1):+.1f} %.")
# The whole mission as metrics.csv gives it (docs/metrics.md "Missions in metrics.csv").
metrics = list(csv.DictReader(open(sys.argv[2])))
def g(r, c, scale=1.0, fmt="{:.2f}"):
    x = float(r[c])
    return "-" if math.isnan(x) else fmt.format(x * scale)
print()
print("metrics.csv, the whole mission: the worst leg after its 60 s transient, the worst inflection, "
      "and each leg's depth rate against its command (the guidance's in sawtooth_density, else the leg trim's).")
print()
print("| scenario | ctrl | yos complete | worst leg abs(xi error) max / mean over legs [deg] | worst leg's xi settling [s] | worst overshoot [m] | depth-rate error, mean [cm/s] | energy per km [kJ/km] |")
print("|---|---|---|---|---|---|---|---|")
for r in metrics:
    print(f"| {r['scenario']} | {r['controller']} | {g(r, 'yos_complete', fmt='{:.0f}')} | "
          f"{g(r, 'leg_xi_error_max')} / {g(r, 'leg_xi_error_mean', fmt='{:.3f}')} | {g(r, 'leg_xi_settling_max', fmt='{:.1f}')} | "
          f"{g(r, 'overshoot_max')} | {g(r, 'leg_depth_rate_error', 100, '{:.2f}')} | {g(r, 'energy_per_km', 1e-3)} |")
PY
}
comparison() {  # the paper's claims next to the measured numbers, one sentence per row
  "$PY" - "$@" <<'PY'
import csv, math, sys
deg = 180 / math.pi
def rows(p): return {(r["scenario"], r["controller"]): r for r in csv.DictReader(open(p))}
cascade, step, shaped = (rows(p) for p in sys.argv[1:4])
def f(v, scale=1.0, fmt="{:.2g}"):
    x = float(v)
    return "-" if math.isnan(x) else fmt.format(x * scale)
print("| claim (paper) | paper's value | measured: cascade STW / VGSTW | measured: paper law, step / shaped, STW / VGSTW | verdict |")
print("|---|---|---|---|---|")
def pair(tab, sc, key, scale=1.0, fmt="{:.2g}"):
    return " / ".join(f(tab[(sc, c)][key], scale, fmt) if (sc, c) in tab else "-" for c in ("stw", "vgstw"))
def ok(tab, sc):
    return all(tab[(sc, c)]["status"] == "ok" for c in ("stw", "vgstw") if (sc, c) in tab)
for sc, label in (("nominal", "nominal"), ("parameter_variation", "parameter variation"), ("disturbance", "disturbance")):
    ts_c = [float(cascade[(sc, c)]["theta_settling_time"]) for c in ("stw", "vgstw")]
    if abs(ts_c[0] - ts_c[1]) < 1:
        verdict = ("not reproduced; cannot be told apart in this setup: both settle alike (difference %.2f s), "
                   "the settling is the reference shaper's and the matched delta1 enters the inner loop, "
                   "which rejects it (\"The laws compared on a pitch moment\" below: a disturbance the pitch loop sees)"
                   % abs(ts_c[0] - ts_c[1]))
    else:
        verdict = ("not a like-for-like test: the cascade's 0.25 s outer loops carry different gains (docs/cascade.md "
                   "\"Multi-rate\"); VGSTW settles %.2f s %s; at single rate both settle alike"
                   % (abs(ts_c[0] - ts_c[1]), "sooner" if ts_c[1] < ts_c[0] else "later"))
    print(f"| {label}: pitch settles in ~8 s (VGSTW) vs ~10 s (STW) | 8 / 10 s | {pair(cascade, sc, 'theta_settling_time', fmt='{:.3g}')} s | "
          f"{'leaves the envelope' if not ok(step, sc) else pair(step, sc, 'theta_settling_time', fmt='{:.3g}')} / {pair(shaped, sc, 'theta_settling_time', fmt='{:.3g}')} s | {verdict} |")
for sc in ("disturbance", "nominal"):
    s1 = [float(cascade[(sc, c)]["s1_band"]) for c in ("stw", "vgstw")]
    sm = [float(cascade[(sc, c)]["s_m_band"]) for c in ("stw", "vgstw")]
    verdict = ("not reproduced; cannot be told apart in this setup: the s1 bands are within a factor of 10 (STW %.1e, VGSTW %.1e rad/s); "
               "the matched delta1 enters the inner loop, whose s_m bands are STW %.1e, VGSTW %.1e m/s" % (s1[0], s1[1], sm[0], sm[1]))
    print(f"| {sc}: \\|s1\\| < 5e-5 (VGSTW) vs 5e-3 (STW) | 5e-5 / 5e-3 rad/s | {pair(cascade, sc, 's1_band')} rad/s | "
          f"{'-' if not ok(step, sc) else pair(step, sc, 's1_band')} / {pair(shaped, sc, 's1_band')} rad/s | {verdict} |")
PY
}
vehicles() {  # Graver's glider beside the field-calibrated Slocum, same manoeuvre
  "$PY" - "$1" <<'PY'
import csv, math, sys
rows = {(r["scenario"], r["controller"]): r for r in csv.DictReader(open(sys.argv[1]))}
def f(v, scale=1.0, fmt="{:.3g}"):
    x = float(v)
    return "-" if math.isnan(x) else fmt.format(x * scale)
print("| vehicle | ctrl | status | theta settle [s] | m_em settle [s] | mean speed [m/s] | mean depth rate [m/s] | min speed [m/s] | mass travel [mm/min] | ballast pumped [g/min] |")
print("|---|---|---|---|---|---|---|---|---|---|")
for sc, name in (("nominal", "Graver's sample glider"), ("slocum_comet", "Slocum Comet (field-calibrated)")):
    for c in ("stw", "vgstw"):
        r = rows.get((sc, c))
        if r is None:
            continue
        status = r["status"].replace("|", "\\|")
        print(f"| {name} | {c} | {status} | {f(r['theta_settling_time'], fmt='{:.2f}')} | "
              f"{f(r['m_em_settling_time'], fmt='{:.2f}')} | {f(r['speed_mean'])} | {f(r['depth_rate_mean'])} | "
              f"{f(r['speed_min'])} | {f(r['mass_travel_rate'], 1000)} | {f(r['ballast_pumped_rate'], 1000)} |")
PY
}
{
  echo "# Results"
  echo
  echo "Generated by \`bash scripts/results.sh\` (do not edit by hand). Definitions: [docs/metrics.md](metrics.md)."
  echo "60 s runs, Ts = 1 ms (every loop; the \`*_4hz\` files run the cascade's pitch and buoyancy loops at 0.25 s), sampled mode, actuator limits and rail of each scenario file. Bands,"
  echo "mass travel and ballast pumped are measured over the steady window (the last 20 s)."
  echo
  echo "## STW vs VGSTW, measured against the paper's claims"
  echo
  comparison "$tmp/cascade-rk4/metrics.csv" "$tmp/paper-rk4/metrics.csv" "$tmp/paper-shaped/metrics.csv"
  for s in cascade paper; do
    echo
    if [ "$s" = cascade ]; then echo "## Cascade structure (default; shaped pitch reference)"; else echo "## The paper's single-loop law (sign corrected, Table 3 gains, the paper's step)"; fi
    for i in rk4 cvode; do
      echo
      echo "### plant integrator: $i"
      echo
      table "$tmp/$s-$i/metrics.csv"
    done
  done
  echo
  echo "## The paper's single-loop law with the shaped pitch reference (RK4)"
  echo
  echo "The same law and gains, with theta_d(t) shaped (8 deg/s, 4 deg/s^2) instead of the step:"
  echo
  table "$tmp/paper-shaped/metrics.csv"
  echo
  echo "## The paper's law continued past the envelope (\`--continue-past-envelope\`)"
  echo
  echo "The first exit stays the status; the run goes on until the state is no longer finite"
  echo "(t_end), so the pitch transient the paper reports can be seen next to the internal states."
  echo
  table "$tmp/paper-continued/metrics.csv"
  echo
  echo "## Missions: the sawtooth, in still water, in a sheared current and through a thermocline"
  echo
  echo "\`sawtooth\`: 5 yos between 5 m and 50 m at +-25 deg and 0.3 m/s through the water, then a"
  echo "climb to 1 m (docs/scenarios.md \"Missions\"); \`sawtooth_shear\`: the same in a current of"
  echo "+0.2 m/s (with the heading) at the surface to -0.1 m/s at 50 m; \`sawtooth_density\`: the same"
  echo "through a 1.5 kg/m^3 thermocline at 25 m with vertical-speed guidance on each leg (docs/scenarios.md"
  echo "\"Guidance on a mission\"; without it the first dive stalls at 32 m). Cascade, RK4, Ts = 1 ms,"
  echo "energy with the \`[energy]\` defaults (pump efficiency 0.5, valve 1 W while open, 24.4 cm^3/s, 1 cm^3 play, drive"
  echo "efficiency 0.5, hotel 0.5 W; docs/model.md \"Energy\"). Totals over the yos of yos.csv"
  echo "(docs/metrics.md \"Per yo\"); energy per km over ground."
  echo
  mission_table "$tmp/mission/yos.csv" "$tmp/mission/metrics.csv"
  echo
  echo "The pump's energy is mostly the hydraulic work of the ballast swaps (0.095 kg at 50 m:"
  echo "g z dm / 0.5 = 93 J per yo): the valve is priced by the volume let in (1 W for dV / 24.4 cm^3/s)"
  echo "and the meter sees the ballast through the engine's 1 cm^3 play, so the sample-to-sample"
  echo "reversals of the ideal actuators' sliding-mode u_b cost nothing, as no real pump runs for them"
  echo "(docs/model.md \"Energy\": the measurement against the servo pump, and the meter before)."
  echo
  for sc in sawtooth sawtooth_shear; do
    for fig in mission_path energy_per_yo mission_traces; do
      echo "![$sc $fig](figures/mission/${sc}_${fig}.png)"
    done
  done
  echo
  echo "## Studies: model error, sensors, estimation"
  echo
  echo "Rows of the tables above: \`model_mismatch\` (plant hydrodynamics +-30 %, added masses +20 %,"
  echo "r_p3 -20 %, the controllers' model Graver's), \`sensor_noise\` (datasheet-like noise, v1 and v3"
  echo "exact), \`estimator_in_loop\` (the same noise, no velocity log: v1 and v3 from the EKF,"
  echo "docs/estimation.md). The EKF's speed error in the loop:"
  echo
  echo "![EKF speed error](figures/estimation/ekf_speed_error.png)"
  echo
  cat "$tmp/robustness.md"
  echo
  echo "## Field validation: the flight model on a Slocum record"
  echo
  echo "The calibration of [docs/field-validation.md](field-validation.md) (\`tools/field_validation.py\`):"
  echo "drag, hull volume and compressibility fitted to the vertical speed on the first half of the Comet"
  echo "record, scored on the second half against the pressure's depth rate (w) and the ADCP (U)."
  echo
  "$PY" tools/field_validation.py "$calibrate" --figures docs/figures/field --markdown
  echo
  echo "The calibrated Slocum (\`slocum_comet\`, 0.29 m/s) and Graver's glider (\`nominal\`, 0.3 m/s) flying the"
  echo "same -25 -> +25 deg manoeuvre with the cascade (RK4):"
  echo
  vehicles "$tmp/cascade-rk4/metrics.csv"
  echo
  echo "The Slocum's net buoyancy settles later because its pump swings the 0.378 kg between the trims at"
  echo "0.045 kg/s (8.4 s); mass travel and ballast pumped in the last 20 s are the controllers' residual"
  echo "chatter (the same gains on both vehicles), not the vehicles'."
  echo
  echo "## Slocum-like actuators: the paper's idealisation against servo drives"
  echo
  echo "The paper's scenarios fly idealised actuators (the commanded w1 and u_b act as given); the"
  echo "\`slocum_*\` files fly servo drives ([docs/actuators.md](actuators.md)): a constant-speed battery"
  echo "servo with a deadband and an on/off pump, with retuned outer gains. RK4, Ts = 1 ms."
  echo
  bash scripts/results_actuators.sh "$sim" "$tmp/slocum"
  echo
  echo "Pilot units (net buoyancy in cm^3, buoyant positive; battery in mm):"
  echo
  for fig in pitch_buoyancy internal glide_path; do
    echo "![slocum_manoeuvre $fig](figures/slocum/slocum_manoeuvre_${fig}.png)"
  done
  echo
  echo "## The autopilot at a glider's cycle"
  echo
  echo "The outer loops at T = 0.25, 1 and 4 s ([docs/autopilot-rate.md](autopilot-rate.md) \"In the"
  echo "cascade\"): settling time (2 %) / mean pitch error over the last 10 s, 120 s, ideal actuators."
  echo
  bash scripts/results_autopilot.sh "$sim" "$tmp/autopilot"
  echo
  bash scripts/results_comparison.sh "$sim" "$tmp/comparison" figures/comparison
  echo
  echo "## Figures"
  echo
  for sc in nominal disturbance parameter_variation; do
    for fig in pitch_buoyancy internal; do
      echo "![paper-continued $sc $fig](figures/paper-continued/${sc}_${fig}.png)"
    done
  done
  for s in cascade paper; do
    for sc in nominal disturbance parameter_variation; do
      for fig in pitch_buoyancy sliding internal; do
        echo "![$s $sc $fig](figures/$s/${sc}_${fig}.png)"
      done
    done
  done
} > docs/results.md
mkdir -p docs/figures
for s in cascade paper paper-continued; do
  rm -rf "docs/figures/$s"
  src="$tmp/$s-rk4"
  [ "$s" = paper-continued ] && src="$tmp/paper-continued"
  "$PY" tools/plot_traces.py "$src" --out "docs/figures/$s" >/dev/null
  # keep the three figures the results page shows
  find "docs/figures/$s" -name '*.png' ! -name '*_pitch_buoyancy.png' ! -name '*_sliding.png' \
    ! -name '*_internal.png' -delete
done
rm -rf docs/figures/mission
"$PY" tools/plot_mission.py "$tmp/mission" --out docs/figures/mission >/dev/null
rm -rf docs/figures/slocum
"$PY" tools/plot_traces.py "$tmp/slocum" --scenario slocum_manoeuvre --pilot-units \
  --out docs/figures/slocum >/dev/null
find docs/figures/slocum -name '*.png' ! -name '*_pitch_buoyancy.png' ! -name '*_internal.png' \
  ! -name '*_glide_path.png' -delete
# The EKF's speed error in the estimator-in-the-loop study (the true state against what the
# control law used).
mkdir -p docs/figures/estimation
"$PY" - "$tmp/cascade-rk4" docs/figures/estimation/ekf_speed_error.png <<'PY'
import csv, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(7, 3.2))
for c in ("stw", "vgstw"):
    path = os.path.join(sys.argv[1], f"estimator_in_loop_{c}.csv")
    if not os.path.exists(path):
        continue
    t, e = [], []
    for i, r in enumerate(csv.DictReader(open(path))):
        if i % 10:
            continue
        t.append(float(r["t"]))
        e.append(100 * math.hypot(float(r["v1"]) - float(r["v1_seen"]), float(r["v3"]) - float(r["v3_seen"])))
    ax.plot(t, e, label=c.upper(), lw=0.8)
ax.axhline(1.0, color="k", ls="--", lw=0.8, label="1 cm/s")
ax.set_xlabel("t [s]")
ax.set_ylabel("|v - v_hat| [cm/s]")
ax.set_title("EKF speed error, estimator_in_loop (seeded sensor noise)")
ax.legend()
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
PY
# The README's summary: the six rows that tell the story (both structures, RK4), between its
# results markers; docs/results.md has every row.
summary=$("$PY" - "$tmp/cascade-rk4/metrics.csv" "$tmp/paper-rk4/metrics.csv" <<'PY'
import csv, math, sys
deg = 180 / math.pi
def f(v, scale=1.0, fmt="{:.3g}"):
    x = float(v)
    return "-" if math.isnan(x) else fmt.format(x * scale)
print("| scenario | structure | ctrl | status | theta settle [s] | theta sse [deg] | m_em settle [s] | s1 band [rad/s] |")
print("|---|---|---|---|---|---|---|---|")
story = [("nominal", "cascade", "stw"), ("nominal", "cascade", "vgstw"),
         ("disturbance", "cascade", "vgstw"), ("nominal_4hz", "cascade", "vgstw"),
         ("slocum_manoeuvre", "cascade", "stw"), ("nominal", "paper", "stw")]
rows = {}
for path in sys.argv[1:]:
    for r in csv.DictReader(open(path)):
        rows[(r["scenario"], r["structure"], r["controller"])] = r
for key in story:
        r = rows[key]
        status = r["status"].replace("|", "\\|")
        print(f"| {r['scenario']} | {r['structure']} | {r['controller']} | {status} | "
              f"{f(r['theta_settling_time'], fmt='{:.2f}')} | {f(r['theta_sse'], deg)} | "
              f"{f(r['m_em_settling_time'], fmt='{:.2f}')} | {f(r['s1_band'])} |")
PY
)
"$PY" - "$summary" <<'PY'
import re, sys
p = "README.md"
s = open(p).read()
begin = "<!-- results:begin (written by scripts/results.sh) -->"
end = "<!-- results:end -->"
a, b = s.index(begin) + len(begin), s.index(end)
open(p, "w").write(s[:a] + "\n" + sys.argv[1] + "\n" + s[b:])
PY
echo "wrote docs/results.md, docs/figures/, the README summary and the docs/aug_sim.md column table"

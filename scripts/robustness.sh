#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The robustness section of docs/results.md (scripts/results.sh includes it): success rates of
# the STW, VGSTW and variable-gain cascades over the Monte Carlo of data/mc/robustness.toml,
# shipped gains against gains tuned by aug_tune, on the same held-out draws.
# Usage: scripts/robustness.sh OUT.md [--draws N] [--evaluations M] [--figures DIR]
#   (after the build; --figures: tools/plot_mc.py's figures of the shipped gains' run into DIR,
#   and the section shows two of them, DIR given relative to docs/)
# About 2-3 minutes on 2 cores with the defaults (200 held-out draws, 60 evaluations each).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/python.sh
out=$1
shift
draws=200
evaluations=60
figures=""
while [ $# -gt 0 ]; do
  case "$1" in
    --draws) draws=$2; shift 2 ;;
    --evaluations) evaluations=$2; shift 2 ;;
    --figures) figures=$2; shift 2 ;;
    *) echo "robustness.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
mc=./build/apps/aug_mc
tune=./build/apps/aug_tune
for b in "$mc" "$tune"; do
  [ -x "$b" ] || { echo "robustness.sh: build $b first" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
file=data/mc/robustness.toml
seed=$(sed -n 's/^holdout_seed = \([0-9]*\).*/\1/p' "$file")
controllers=(stw vgstw vgsta)
# An equal budget per algorithm: the same evaluations and training draws, over the cascade's
# four shared gains and the algorithm's own outer and inner gains (x0.25 .. x4 of the file's,
# log-scaled); aug_tune's own held-out evaluation is aug_mc's below (the same draws): skipped.
for c in "${controllers[@]}"; do
  "$PY" - "$file" "$c" > "$work/robustness_$c.toml" <<'PY'
import re, sys, tomllib
path, c = sys.argv[1:3]
text = open(path).read()
assert text.rstrip().splitlines()[-1].startswith("k_xi"), "[tune.gains] must end the file"
text = re.sub(r"^holdout_draws = .*$", "holdout_draws = 0", text, flags=re.M)
cascade = tomllib.loads(text)["cascade"][c]
own = {"stw": ("k1", "k2"), "generalized": ("k1", "k2", "k3"),
       "variable_gain": ("beta", "epsilon", "delta")}[cascade["algorithm"]]
lines = [f"{loop}.{k} = {{ lo = {cascade[loop][k] / 4!r}, hi = {cascade[loop][k] * 4!r}, log = true }}"
         for loop in ("outer", "inner") for k in own]
print(text.rstrip() + "\n" + "\n".join(lines))
PY
done
"$mc" --scenario "$file" --draws "$draws" --seed "$seed" "${controllers[@]/#/--controller=}" \
  --out "$work/shipped" >/dev/null
for c in "${controllers[@]}"; do
  "$tune" --scenario "$work/robustness_$c.toml" --controller "$c" --max-evaluations "$evaluations" \
    --out "$work/tune-$c" >/dev/null
  "$mc" --scenario "$work/tune-$c/robustness_${c}_tuned.toml" --draws "$draws" --seed "$seed" \
    --controller "$c" --out "$work/tuned-$c" >/dev/null
done
if [ -n "$figures" ]; then
  rm -rf "docs/$figures"
  "$PY" tools/plot_mc.py "$work/shipped" --out "docs/$figures" \
    --metrics theta_settling_time >/dev/null
fi
"$PY" - "$work" "$draws" "$seed" "$evaluations" "${controllers[@]}" > "$out" <<'PY'
import csv, os, re, sys
work, draws, seed, evaluations = sys.argv[1:5]
controllers = sys.argv[5:]
def rate(folder, c):
    for r in csv.DictReader(open(os.path.join(folder, "mc_summary.csv"))):
        if r["controller"] == c and r["quantity"] == "success_rate":
            return float(r["value"]), float(r["ci_lo"]), float(r["ci_hi"])
def pct(v):
    return "%.1f %% [%.1f, %.1f]" % tuple(100 * x for x in v)
print("## Robustness: Monte Carlo success rates, shipped and tuned gains")
print()
print(f"`data/mc/robustness.toml` (the paper's disturbance manoeuvre; docs/monte_carlo.md): "
      f"{draws} held-out draws (seed {seed}) of the plant's hydrodynamics x0.7-1.3, the "
      "disturbance amplitudes x0-2 and frequency 0.3-5 rad/s (log-uniform), initial dive "
      "-15..-40 deg and reference climb 15..40 deg at 0.2-0.45 m/s; success = status ok and "
      "pitch sse <= 0.1 deg. Success rate with its 95 % Wilson interval. Tuned: `aug_tune` "
      f"(BOBYQA, the same budget for each: {evaluations} evaluations, 16 training draws of another "
      "seed) over the cascade's c1, c_r, filter_omega and k_xi and the algorithm's own outer and "
      "inner gains (k1, k2 for stw; k1, k2, k3 for vgstw; beta, epsilon, delta for vgsta; "
      "x0.25 .. x4 of the file's), the file's cost weights.")
print()
print("| controller | shipped gains | tuned gains | tuned gains (shipped) | training cost shipped -> tuned |")
print("|---|---|---|---|---|")
for c in controllers:
    report = open(os.path.join(work, f"tune-{c}", "tune_report.md")).read()
    gains = re.findall(r"^\| ([a-z_0-9.]+) \| [^|]+\| [^|]+\| (?:yes|no) \| ([^|]+) \| ([^|]+) \|$",
                       report, re.M)
    cost = re.search(r"^\| \*\*cost\*\* \| \| ([^|]+) \| ([^|]+) \|", report, re.M)
    g = ", ".join(f"{k} {t.strip()} ({s.strip()})" for k, s, t in gains)
    print(f"| {c} | {pct(rate(os.path.join(work, 'shipped'), c))} | "
          f"{pct(rate(os.path.join(work, f'tuned-{c}'), c))} | {g} | "
          f"{cost.group(1).strip()} -> {cost.group(2).strip()} |")
print()
for c in controllers:
    a, b = rate(os.path.join(work, "shipped"), c), rate(os.path.join(work, f"tuned-{c}"), c)
    overlap = "the 95 % intervals overlap: not significant at this number of draws" \
        if b[1] <= a[2] and a[1] <= b[2] else "the 95 % intervals do not overlap"
    print(f"- {c}: tuned {100 * (b[0] - a[0]):+.1f} points ({overlap}).")
print()
print("Failures of the shipped gains by status (`ok`: completed, but the pitch sse over the bound):")
print()
for c in controllers:
    counts = {}
    for r in csv.DictReader(open(os.path.join(work, "shipped", "mc_runs.csv"))):
        if r["controller"] == c and r["success"] == "0":
            counts[r["status"]] = counts.get(r["status"], 0) + 1
    print(f"- {c}: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())))
PY
if [ -n "$figures" ]; then
  {
    echo
    echo "Success against the disturbance amplitude and the hydrodynamic factor (shipped gains;"
    echo "\`tools/plot_mc.py\`, 10 equal-count bins):"
    echo
    echo "![success vs a1]($figures/success_vs_disturbance.a1.png)"
    echo "![success vs hydro]($figures/success_vs_plant.hydro.png)"
  } >> "$out"
fi
echo "wrote $out"

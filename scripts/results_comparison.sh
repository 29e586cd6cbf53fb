#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# "The laws compared on a pitch moment" (scripts/results.sh calls it): every law of
# data/scenarios/pitch_moment_step.toml and pitch_moment_slow.toml (the super-twisting laws at
# 1 ms, lqi, sliding and pilot at their 1 s cycle; datasheet noise, seeds 1-5), and each law's
# error against its actuator activity as its gain level is scaled (the same scale factors for
# every law: k1 x f and k2 x f^2 for stw and vgstw, beta x f^2, epsilon x f and delta x f for
# vgsta, the LQI weight r / f^2 for lqi and sliding, k_p x f for pilot).
# Usage: scripts/results_comparison.sh AUG_SIM WORKDIR FIGDIR   (FIGDIR relative to docs/;
# Markdown to stdout). About a minute on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/python.sh
sim=$1
work=$2
figures=$3
mkdir -p "$work" "docs/$figures"
"$PY" - "$sim" "$work" "$figures" <<'PY'
import csv, math, os, re, subprocess, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sim, work, figures = sys.argv[1:4]
deg = 180 / math.pi
# The files' laws, and lqi and sliding without their holding law (the quiet it buys against the
# rejection it costs): the curves scale those, as the holding law's gain comes from the noise.
laws = ["stw", "vgstw", "vgsta", "lqi_1ms", "lqi", "sliding", "lqi_nohold", "sliding_nohold",
        "pilot"]
swept = ["stw", "vgstw", "vgsta", "lqi_1ms", "lqi_nohold", "sliding_nohold", "pilot"]
seeds = [1, 2, 3, 4, 5]
factors = [0.25, 0.5, 1.0, 2.0, 4.0]
files = {"step": "data/scenarios/pitch_moment_step.toml",
         "slow": "data/scenarios/pitch_moment_slow.toml"}
# The window each measurement covers [s]: after the step; the slow moment's last three periods.
windows = {"step": (60.0, 120.0), "slow": (60.0, 240.0)}

def with_variants(text):
    """The file with [cascade.<law>_nohold]: a copy of lqi and sliding with holding = false."""
    extra = []
    for law in ("lqi", "sliding"):
        copy, inside = [], False
        for line in text.splitlines(keepends=True):
            if line.startswith("["):
                inside = re.match(rf"^\[cascade\.{law}(\.[a-z]+)?\]", line) is not None
                if inside:
                    line = line.replace(f"[cascade.{law}", f"[cascade.{law}_nohold", 1)
                    if line.startswith(f"[cascade.{law}_nohold.lqi]"):
                        line += "holding = false\n"
            if inside:
                copy.append(line)
        assert "\nholding = false\n" in "".join(copy)
        extra.append("".join(copy))
    at = text.index("[sensors]")
    return text[:at] + "".join(extra) + text[at:]

def scaled(text, f):
    """The file with every law's gain level scaled by f (one knob per law, see the header)."""
    out, section = [], ""
    for line in text.splitlines(keepends=True):
        m = re.match(r"^\[([^\]]+)\]", line)
        if m:
            section = m.group(1)
        kv = re.match(r"^(\w+)\s*=\s*([-+0-9.eE]+)(.*)$", line, re.S)
        if kv and f != 1.0:
            key, value, rest = kv.group(1), float(kv.group(2)), kv.group(3)
            power = None
            if section in ("cascade.stw.outer", "cascade.vgstw.outer"):
                power = {"k1": 1, "k2": 2}.get(key)
            elif section == "cascade.vgsta.outer":
                power = {"beta": 2, "epsilon": 1, "delta": 1}.get(key)
            elif section in ("cascade.lqi_1ms.lqi", "cascade.lqi_nohold.lqi",
                             "cascade.sliding_nohold.lqi"):
                power = {"r": -2}.get(key)
            elif section == "cascade.pilot.pilot":
                power = {"k_p": 1}.get(key)
            if power is not None:
                line = f"{key} = {value * f ** power!r}{rest}"
        out.append(line)
    return "".join(out)

def run(kind, seed, f):
    folder = os.path.join(work, f"{kind}_s{seed}_f{f}")
    os.makedirs(folder, exist_ok=True)
    text = open(files[kind]).read()
    assert re.search(r"^seed = 1$", text, re.M)
    path = os.path.join(folder, f"pitch_moment_{kind}.toml")
    text = with_variants(re.sub(r"^seed = 1$", f"seed = {seed}", text, flags=re.M))
    open(path, "w").write(scaled(text, f))
    # 100 Hz rows: the battery's travel is measured on them (the metrics' every-sample travel
    # covers only the last 20 s).
    subprocess.run([sim, "--scenario", path, "--thin", "10", "--out", folder],
                   stdout=subprocess.DEVNULL, check=False)
    return folder

def measure(folder, kind, law):
    """Pitch error RMS / peak [deg], recovery [s], battery travel [mm/min] over the window."""
    lo, hi = windows[kind]
    sq = n = 0
    peak = travel = 0.0
    last_out = lo
    prev = None
    with open(os.path.join(folder, f"pitch_moment_{kind}_{law}.csv")) as fh:
        for r in csv.DictReader(fh):
            t = float(r["t"])
            if t < lo:
                continue
            e = abs(float(r["theta"]) - float(r["theta_target"])) * deg
            sq += e * e
            n += 1
            peak = max(peak, e)
            if e > 0.1:
                last_out = t
            x = float(r["r_p1"])
            if prev is not None:
                travel += abs(x - prev)
            prev = x
    status = next(m["status"] for m in csv.DictReader(open(os.path.join(folder, "metrics.csv")))
                  if m["controller"] == law)
    return {"rms": math.sqrt(sq / n), "peak": peak, "recovery": last_out - lo,
            "travel": travel * 1e3 / ((hi - lo) / 60), "ok": status.startswith("ok")}

results = {}  # (kind, f, law) -> [per-seed measurement]
for kind in files:
    for f in factors:
        for seed in (seeds if f == 1.0 else seeds[:3]):
            folder = run(kind, seed, f)
            for law in (laws if f == 1.0 else swept):
                results.setdefault((kind, f, law), []).append(measure(folder, kind, law))

def mean(rows, k):
    return sum(r[k] for r in rows) / len(rows)

def worst(rows, k):
    return max(r[k] for r in rows)

print("## The laws compared on a pitch moment")
print()
print("A disturbance where the pitch loop sees it (`[disturbance]` moment_*, docs/scenarios.md): "
      "Graver's glider, ideal actuators, datasheet noise (0.1 deg, 0.2 deg/s, 1 cm, 0.1 mm, "
      "0.5 mm/s, 1 g), the nominal -25 -> +25 deg manoeuvre, the pump driven to its set volume. "
      "`pitch_moment_step`: 0.4 N m nose-up from t = 60 s (the mass 5.0 mm further forward "
      "holds the pitch); `pitch_moment_slow`: 0.4 N m amplitude, 60 s period. The super-twisting "
      "laws at 1 ms with the sensor_noise gains; lqi, sliding and pilot designed for and flown "
      "at a 1 s cycle. Measured on 100 Hz trace rows over t = 60-120 s (step) and 60-240 s "
      "(slow): pitch error RMS and peak, the time from the step until the error stays within "
      "0.1 deg, battery travel; mean (worst) over seeds 1-5. `lqi_1ms`: the LQI designed for "
      "and flown at 1 ms (the super-twisting laws' rate); `*_nohold`: lqi and sliding without "
      "the holding law (what its quiet costs).")
print()
print("| law | step: error RMS [deg] | step: peak [deg] | step: back within 0.1 deg [s] | step: travel [mm/min] | slow: error RMS [deg] | slow: peak [deg] | slow: travel [mm/min] | runs ok |")
print("|---|---|---|---|---|---|---|---|---|")
for law in laws:
    a, b = results[("step", 1.0, law)], results[("slow", 1.0, law)]
    cells = [f"{mean(a, 'rms'):.3g} ({worst(a, 'rms'):.3g})",
             f"{mean(a, 'peak'):.3g} ({worst(a, 'peak'):.3g})",
             f"{mean(a, 'recovery'):.1f} ({worst(a, 'recovery'):.1f})",
             f"{mean(a, 'travel'):.3g} ({worst(a, 'travel'):.3g})",
             f"{mean(b, 'rms'):.3g} ({worst(b, 'rms'):.3g})",
             f"{mean(b, 'peak'):.3g} ({worst(b, 'peak'):.3g})",
             f"{mean(b, 'travel'):.3g} ({worst(b, 'travel'):.3g})",
             f"{sum(r['ok'] for r in a + b)}/{len(a + b)}"]
    print(f"| {law} | " + " | ".join(cells) + " |")
print()

# The curves: each law's gain level scaled by f (seeds 1-3 at f != 1, 1-5 at f = 1).
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for ax, kind, key, label in ((axes[0], "slow", "rms", "pitch error RMS, slow moment [deg]"),
                             (axes[1], "step", "peak", "peak pitch error after the step [deg]")):
    for law in swept:
        xs = [mean(results[(kind, f, law)], "travel") for f in factors]
        ys = [mean(results[(kind, f, law)], key) for f in factors]
        ax.loglog(xs, ys, "o-", label=law)
        ax.annotate("x1", (xs[factors.index(1.0)], ys[factors.index(1.0)]), fontsize=7)
    ax.set_xlabel(f"battery travel, {kind} [mm/min]")
    ax.set_ylabel(label)
    ax.grid(True, which="both", alpha=0.3)
axes[0].legend(fontsize=8)
fig.suptitle("Error against battery activity, each law's gain level x0.25 .. x4")
fig.tight_layout()
fig.savefig(os.path.join("docs", figures, "error_vs_activity.png"), dpi=90)

print("Error against activity: each law's gain level scaled by f = " +
      ", ".join(f"{f:g}" for f in factors) + " (seeds 1-3 away from f = 1); slow moment, "
      "pitch error RMS [deg] / battery travel [mm/min]:")
print()
print("| law | " + " | ".join(f"f = {f:g}" for f in factors) + " |")
print("|---|" + "---|" * len(factors))
for law in swept:
    cells = []
    for f in factors:
        rows = results[("slow", f, law)]
        ok = sum(r["ok"] for r in rows)
        cells.append(f"{mean(rows, 'rms'):.3g} / {mean(rows, 'travel'):.3g}" +
                     ("" if ok == len(rows) else f" ({len(rows) - ok} not ok)"))
    print(f"| {law} | " + " | ".join(cells) + " |")
print()
print(f"![error against activity]({figures}/error_vs_activity.png)")
print()

# At equal effort: the lowest error each law reaches among its scaled gain levels whose battery
# travel is within a budget (its error-activity front); two laws cannot be told apart at a
# budget where their best errors are within 20 % of each other.
budgets = [30.0, 40.0, 60.0]

def best(law, kind, key, budget):
    rows = [results[(kind, f, law)] for f in factors]
    fits = [mean(r, key) for r in rows if mean(r, "travel") <= budget and all(x["ok"] for x in r)]
    return min(fits) if fits else None

print("At equal battery activity: the lowest error among a law's gain levels (all runs ok) whose "
      "travel is within the budget; '-' where none is:")
print()
print("| law | " + " | ".join(f"slow: RMS within {b:g} mm/min [deg]" for b in budgets) + " | " +
      " | ".join(f"step: peak within {b:g} mm/min [deg]" for b in budgets) + " |")
print("|---|" + "---|" * (2 * len(budgets)))
for law in swept:
    cells = []
    for kind, key in (("slow", "rms"), ("step", "peak")):
        for b in budgets:
            v = best(law, kind, key, b)
            cells.append("-" if v is None else f"{v:.3g}")
    print(f"| {law} | " + " | ".join(cells) + " |")
print()

def verdict(p, q):
    said = []
    for kind, key, what in (("slow", "rms", "slow-moment RMS"), ("step", "peak", "step peak")):
        parts = []
        for b in budgets:
            x, y = best(p, kind, key, b), best(q, kind, key, b)
            if x is None or y is None:
                continue
            r = x / y
            parts.append(f"{b:g} mm/min: " + ("cannot be told apart" if abs(r - 1) <= 0.2 else
                         f"{p if r < 1 else q} lower by x{max(r, 1 / r):.2g}") +
                         f" ({x:.3g} / {y:.3g} deg)")
        if parts:
            said.append(f"{what} at " + ", ".join(parts))
    return "; ".join(said) if said else "no common budget"

for p, q in (("stw", "vgstw"), ("stw", "vgsta"), ("vgstw", "vgsta"), ("stw", "lqi_1ms"),
             ("lqi_nohold", "sliding_nohold"), ("sliding_nohold", "pilot")):
    print(f"- {p} / {q}: {verdict(p, q)}.")
PY

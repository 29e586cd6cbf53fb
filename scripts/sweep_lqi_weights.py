#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# The LQI outer law's weights swept on a scenario file (docs/autopilot-rate.md "Servo drives"):
# q_theta x q_omega x q_integral x r over a grid, the cascade `lqi` flown at the outer sample time
# T; prints the sets that meet the accuracy and stillness bounds, fastest first, and the fastest
# sets overall.
# Usage: scripts/sweep_lqi_weights.py [--sim build/apps/aug_sim] [--scenario
#        data/scenarios/slocum_manoeuvre.toml] [--T 4] [--error-deg 0.02] [--travel-mm-min 1]
import argparse
import csv
import itertools
import math
import os
import re
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor

ap = argparse.ArgumentParser(description=__doc__)
ap.add_argument("--sim", default="build/apps/aug_sim")
ap.add_argument("--scenario", default="data/scenarios/slocum_manoeuvre.toml")
ap.add_argument("--T", default="4", help="outer sample time [s]")
ap.add_argument("--error-deg", type=float, default=0.02, help="final-10-s pitch error bound [deg]")
ap.add_argument("--travel-mm-min", type=float, default=1.0,
                help="battery travel after settling bound [mm/min]")
ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
args = ap.parse_args()

text = open(args.scenario).read()
table = re.search(r"^\[cascade\.lqi\.lqi\][^\n]*\n((?:(?!\[)[^\n]*\n)*)", text, re.M)
if not table:
    raise SystemExit(f"{args.scenario}: no [cascade.lqi.lqi] table")
grid = list(itertools.product([1e3, 3e3, 1e4, 3e4, 1e5], [0, 1e3, 1e4, 1e5], [1e2, 1e3, 1e4],
                              [1e1, 1e2, 1e3, 1e4]))
tmp = tempfile.mkdtemp(prefix="aug_sweep_")


def run(weights):
    q_theta, q_omega, q_integral, r = weights
    tag = "_".join(f"{w:g}" for w in weights)
    body = f"q_theta = {q_theta}\nq_omega = {q_omega}\nq_integral = {q_integral}\nr = {r}\n"
    path = os.path.join(tmp, f"{tag}.toml")
    open(path, "w").write(text[:table.start(1)] + body + text[table.end(1):])
    out = os.path.join(tmp, tag)
    subprocess.run([args.sim, "--scenario", path, "--controller", "lqi", "--outer-sample-time",
                    args.T, "--out", out, "--jobs", "1", "--thin", "100000"], capture_output=True)
    m = list(csv.DictReader(open(os.path.join(out, "metrics.csv"))))[0]
    return (weights, float(m["theta_settling_time"]), float(m["theta_sse"]) * 180 / math.pi,
            float(m["mass_settled_travel_rate"]) * 1e3, m["status"].split(":")[0])


with ThreadPoolExecutor(args.jobs) as ex:
    runs = [x for x in ex.map(run, grid) if not math.isnan(x[1])]
runs.sort(key=lambda x: x[1])
fmt = "q_theta {:g}, q_omega {:g}, q_integral {:g}, r {:g}: {:.1f} s / {:.4f} deg / {:.2f} mm/min, {}"
meeting = [x for x in runs if x[2] <= args.error_deg and x[3] <= args.travel_mm_min]
print(f"{len(grid)} weight sets at T = {args.T} s; {len(meeting)} within {args.error_deg} deg "
      f"and {args.travel_mm_min} mm/min (settling / error / travel after settling):")
for x in meeting[:10]:
    print(fmt.format(*x[0], *x[1:]))
print("fastest overall:")
for x in runs[:5]:
    print(fmt.format(*x[0], *x[1:]))

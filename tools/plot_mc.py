#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Figures of an aug_mc folder (docs/monte_carlo.md): the success rate against each drawn
variable (10 equal-count bins, one line per controller) and histograms of the metrics.

Usage: tools/plot_mc.py DIR [--out FIGDIR] [--metrics name,name,...]
Writes FIGDIR/success_vs_<variable>.png and FIGDIR/hist_<metric>.png (FIGDIR default DIR/figures).
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--out")
    ap.add_argument("--metrics", default="theta_settling_time,theta_sse,iae_theta,mass_travel_rate")
    a = ap.parse_args()
    path = os.path.join(a.dir, "mc_runs.csv")
    if not os.path.exists(path):
        sys.exit(f"plot_mc.py: no {path}")
    rows = list(csv.DictReader(open(path)))
    if not rows:
        sys.exit(f"plot_mc.py: {path} has no runs")
    cols = list(rows[0].keys())
    variables = cols[2:cols.index("status")]
    controllers = list(dict.fromkeys(r["controller"] for r in rows))
    out = a.out or os.path.join(a.dir, "figures")
    os.makedirs(out, exist_ok=True)
    for v in variables:
        fig, ax = plt.subplots(figsize=(6, 3.2))
        for c in controllers:
            pts = sorted((float(r[v]), r["success"] == "1") for r in rows if r["controller"] == c)
            n = max(1, len(pts) // 10)
            xs, ys = [], []
            for i in range(0, len(pts), n):
                b = pts[i:i + n]
                xs.append(sum(x for x, _ in b) / len(b))
                ys.append(100 * sum(s for _, s in b) / len(b))
            ax.plot(xs, ys, marker="o", ms=3, label=c)
        ax.set_xlabel(v)
        ax.set_ylabel("success [%]")
        ax.set_ylim(-5, 105)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"success_vs_{v}.png"), dpi=100)
        plt.close(fig)
    for m in a.metrics.split(","):
        if m not in cols:
            sys.exit(f"plot_mc.py: no metric column '{m}' (columns: {', '.join(cols)})")
        fig, ax = plt.subplots(figsize=(6, 3.2))
        for c in controllers:
            vals = [float(r[m]) for r in rows if r["controller"] == c]
            vals = [x for x in vals if math.isfinite(x)]
            if vals:
                ax.hist(vals, bins=30, histtype="step", label=c)
        ax.set_xlabel(m)
        ax.set_ylabel("runs")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"hist_{m}.png"), dpi=100)
        plt.close(fig)
    print(f"plot_mc.py: figures in {out}")


if __name__ == "__main__":
    main()

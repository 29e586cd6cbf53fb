#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Figures of a mission run from an aug_sim output folder.

Usage: plot_mission.py DIR [--out FIGDIR] [--scenario NAME ...] [--format png|svg|pdf]

For every mission scenario in DIR (traces <scenario>_<controller>.csv with the leg/yo columns and
DIR/yos.csv) writes, into FIGDIR (default DIR/figures):
  <scenario>_mission_path.<fmt>     depth z against x over ground, the depth band (z_climb, z_dive)
                                    and the inflection points (leg switches) of each controller
  <scenario>_energy_per_yo.<fmt>    energy per consumer (pump, drive, hotel) per yo, bars per
                                    controller
  <scenario>_mission_traces.<fmt>   pitch and its reference, net buoyancy, glide angle and its
                                    leg's reference, against time
Exit status: 0 written, 1 bad input files, 2 usage errors.
"""
import argparse
import csv
import math
import os
import sys

PROG = "plot_mission.py"
COLUMNS = ("t", "x", "z", "theta", "theta_ref", "m_em", "m_em_ref", "xi", "xi_target", "leg",
           "yo", "z_target")
RAD2DEG = 180.0 / math.pi
COLORS = {"stw": "tab:blue", "vgstw": "tab:orange", "vgsta": "tab:green"}


class DataError(Exception):
    pass


def read_csv(path, columns=None):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames is None:
                raise DataError(f"{path}: empty file")
            if columns:
                missing = [c for c in columns if c not in reader.fieldnames]
                if missing:
                    raise DataError(f"{path}: missing column(s): {', '.join(missing)} "
                                    f"(not a mission trace of this aug_sim?)")
            rows = list(reader)
    except OSError as e:
        raise DataError(f"{path}: {e.strerror or e}") from None
    except (csv.Error, UnicodeDecodeError) as e:
        raise DataError(f"{path}: not a valid CSV file: {e}") from None
    return rows


def number(text, where):
    try:
        return float(text)
    except ValueError:
        raise DataError(f"{where}: not a number: {text!r}") from None


def trace(path):
    rows = read_csv(path, COLUMNS)
    if not rows:
        raise DataError(f"{path}: no data rows")
    return {c: [number(r[c], f"{path}, column {c}") for r in rows] for c in COLUMNS}


def main(argv=None):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("dir")
    p.add_argument("--out")
    p.add_argument("--scenario", nargs="+", action="extend", default=None)
    p.add_argument("--format", default="png", choices=("png", "svg", "pdf"))
    p.add_argument("--dpi", type=int, default=110)
    args = p.parse_args(sys.argv[1:] if argv is None else argv)
    try:
        return run(args)
    except DataError as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return 1


def run(args):
    yos_path = os.path.join(args.dir, "yos.csv")
    if not os.path.isdir(args.dir):
        print(f"{PROG}: error: {args.dir}: not a directory", file=sys.stderr)
        return 2
    if not os.path.exists(yos_path):
        raise DataError(f"{yos_path}: missing (aug_sim writes it for scenarios with [mission])")
    yos = read_csv(yos_path, ("scenario", "controller", "yo", "E_pump", "E_drive", "E_hotel"))
    scenarios = sorted({r["scenario"] for r in yos})
    if args.scenario:
        unknown = [s for s in args.scenario if s not in scenarios]
        if unknown:
            print(f"{PROG}: error: no mission scenario {', '.join(unknown)} in {yos_path} "
                  f"(there: {', '.join(scenarios)})", file=sys.stderr)
            return 2
        scenarios = [s for s in scenarios if s in args.scenario]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    out = args.out or os.path.join(args.dir, "figures")
    os.makedirs(out, exist_ok=True)
    for sc in scenarios:
        rows = [r for r in yos if r["scenario"] == sc]
        ctrls = list(dict.fromkeys(r["controller"] for r in rows))
        runs = {}
        for c in ctrls:
            path = os.path.join(args.dir, f"{sc}_{c}.csv")
            if os.path.exists(path):
                runs[c] = trace(path)
        save = lambda fig, name: (fig.savefig(os.path.join(out, f"{sc}_{name}.{args.format}"),
                                              dpi=args.dpi), plt.close(fig),
                                  print(os.path.join(out, f"{sc}_{name}.{args.format}")))
        # The x-z path, the band and the inflections.
        fig, ax = plt.subplots(figsize=(10, 4.5))
        bands = set()
        for c, d in runs.items():
            col = COLORS.get(c)
            ax.plot(d["x"], d["z"], lw=0.9, color=col, label=c.upper())
            sw = [i for i in range(1, len(d["leg"])) if d["leg"][i] != d["leg"][i - 1]]
            ax.plot([d["x"][i] for i in sw], [d["z"][i] for i in sw], "v", ms=5, color=col,
                    mec="k", mew=0.4, label=f"{c.upper()} inflections")
            bands.update(z for z in d["z_target"] if z > 0)
        for z in sorted(bands):
            ax.axhline(z, color="gray", ls="--", lw=0.8)
        ax.axhline(0, color="tab:cyan", lw=1.0, label="sea surface")
        ax.invert_yaxis()
        ax.set_xlabel("x over ground [m]")
        ax.set_ylabel("depth z [m]")
        ax.set_title(f"{sc}: path, depth band (dashed) and inflections")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=2)
        fig.tight_layout()
        save(fig, "mission_path")
        # Energy per consumer per yo.
        fig, ax = plt.subplots(figsize=(10, 4))
        width = 0.8 / max(1, len(ctrls))
        hatches = {"E_pump": "", "E_drive": "//", "E_hotel": ".."}
        for k, c in enumerate(ctrls):
            cr = [r for r in rows if r["controller"] == c]
            xs = [number(r["yo"], yos_path) + (k - (len(ctrls) - 1) / 2) * width for r in cr]
            bottom = [0.0] * len(cr)
            for e, h in hatches.items():
                v = [number(r[e], yos_path) for r in cr]
                ax.bar(xs, v, width, bottom=bottom, color=COLORS.get(c), hatch=h,
                       edgecolor="k", lw=0.3, label=f"{c.upper()} {e[2:]}")
                bottom = [b + x for b, x in zip(bottom, v)]
        ax.set_xlabel("yo")
        ax.set_ylabel("energy [J]")
        ax.set_title(f"{sc}: energy per consumer per yo (pump plain, drive //, hotel ..)")
        ax.legend(fontsize=7, ncol=len(ctrls))
        ax.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        save(fig, "energy_per_yo")
        # Pitch, buoyancy, glide angle against time.
        fig, ax = plt.subplots(3, 1, figsize=(10, 7), sharex=True)
        for c, d in runs.items():
            col = COLORS.get(c)
            ax[0].plot(d["t"], [v * RAD2DEG for v in d["theta"]], lw=0.8, color=col, label=c.upper())
            ax[1].plot(d["t"], [v * 1000 for v in d["m_em"]], lw=0.8, color=col)
            ax[2].plot(d["t"], [v * RAD2DEG for v in d["xi"]], lw=0.8, color=col)
        if runs:
            d = next(iter(runs.values()))
            ax[0].plot(d["t"], [v * RAD2DEG for v in d["theta_ref"]], "k--", lw=0.6,
                       label="theta_ref")
            ax[1].plot(d["t"], [v * 1000 for v in d["m_em_ref"]], "k--", lw=0.6)
            ax[2].plot(d["t"], [v * RAD2DEG for v in d["xi_target"]], "k--", lw=0.6,
                       label="leg's glide angle")
        ax[0].set_ylabel("theta [deg]")
        ax[1].set_ylabel("m_em [g]")
        ax[2].set_ylabel("xi [deg]")
        ax[2].set_xlabel("t [s]")
        ax[0].legend(fontsize=8)
        ax[2].legend(fontsize=8)
        for a in ax:
            a.grid(alpha=0.3)
        ax[0].set_title(f"{sc}: pitch, net buoyancy and glide angle over the mission")
        fig.tight_layout()
        save(fig, "mission_traces")
    return 0


if __name__ == "__main__":
    sys.exit(main())

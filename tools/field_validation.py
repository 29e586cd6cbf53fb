#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The field validation of the flight model (docs/field-validation.md): run aug_calibrate on the
shipped Slocum record with the documented fit, draw the figures and print the results section.

    /usr/bin/python3 tools/field_validation.py build/apps/aug_calibrate --figures docs/figures/field \
        [--markdown]

Figures (PNG): field_series.png (measured vs modelled vertical speed and speed through water over
the record), field_residuals.png (held-out residual histograms), field_inflection.png (a zoom on
an inflection at the bottom of a held-out dive). --markdown prints the results section
(scripts/results.sh puts it into docs/results.md). Exit 0 on success, 1 when aug_calibrate fails,
3 without matplotlib. Only the standard library, numpy and matplotlib (Agg) are used.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "field", "comet_2016.csv")
# The documented calibration: drag, hull volume and compressibility fitted to the vertical speed
# on the first half of the record; the lift (a_w from aspect ratio 7 and 43 deg sweep, a_h 3.8)
# and C_d1 = 10.5 kept from the literature, because the vertical speed does not identify them.
FIT_ARGS = ["--fit", "C_d0:0.05:0.5", "--fit", "V_g:0.068:0.071", "--fit", "kappa:0:2e-9",
            "--train", "0:0.5", "--test", "0.5:1", "--min-depth", "10", "--max-depth", "35",
            "--dzdt-window", "10", "--pitch-window", "10", "--cvode"]


def run(calibrate, series=None, extra=()):
    cmd = [calibrate, "--data", DATA] + FIT_ARGS + list(extra)
    if series:
        cmd += ["--series", series]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.stderr.write(f"field_validation.py: {' '.join(cmd)} failed ({p.returncode}):\n"
                         f"{p.stderr}")
        sys.exit(1)
    return p.stdout, json.loads(p.stdout)


def read_series(path):
    import numpy as np
    return np.genfromtxt(path, delimiter=",", names=True)


def figures(d, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError:
        sys.stderr.write("field_validation.py: matplotlib/numpy not available\n")
        sys.exit(3)
    os.makedirs(out, exist_ok=True)
    t = d["t"] / 3600
    kept = d["adcp_kept"] > 0
    fig, ax = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    ax[0].plot(t, 100 * d["w_meas"], "k", lw=0.6, label="from pressure (10 s filter)")
    ax[0].plot(t, 100 * d["w_steady"], "C0", lw=0.6, label="steady state")
    ax[0].plot(t, 100 * d["w_dynamic"], "C3", lw=0.6, label="dynamic")
    ax[0].set_ylabel("depth rate [cm/s], down +")
    ax[0].legend(loc="upper right", fontsize=8)
    ua = np.where(kept, d["U_adcp"], np.nan)
    ux = np.where(~kept, d["U_adcp"], np.nan)
    ax[1].plot(t, 100 * ua, "k", lw=0.8, label="ADCP")
    ax[1].plot(t, 100 * ux, color="0.6", lw=0.8, label="ADCP, dropped profile")
    ax[1].plot(t, 100 * d["U_steady"], "C0", lw=0.6, label="steady state")
    ax[1].plot(t, 100 * d["U_dynamic"], "C3", lw=0.6, label="dynamic")
    ax[1].set_ylabel("speed through water [cm/s]")
    ax[1].set_xlabel("time since 17:51 UTC [h]")
    ax[1].set_ylim(0, 60)
    for a in ax:
        a.axvline(t[-1] / 2, color="k", ls=":", lw=0.8)
    ax[1].text(t[-1] / 2, 2, " held out ->", fontsize=8)
    ax[1].legend(loc="upper left", fontsize=8, ncol=4)
    fig.suptitle("Slocum Comet, Baltic 2016: flight model calibrated on the first half")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "field_series.png"), dpi=100)
    plt.close(fig)

    test = d["test"] > 0
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.5))
    bins = np.linspace(-8, 8, 81)
    for name, c in (("steady", "C0"), ("dynamic", "C3")):
        ax[0].hist(100 * (d["w_" + name] - d["w_meas"])[test], bins, histtype="step", color=c,
                   label=name)
        m = test & kept & np.isfinite(d["U_adcp"])
        ax[1].hist(100 * (d["U_" + name] - d["U_adcp"])[m], bins, histtype="step", color=c,
                   label=name)
    ax[0].set_xlabel("modelled - measured depth rate [cm/s]")
    ax[1].set_xlabel("modelled - ADCP speed through water [cm/s]")
    for a in ax:
        a.set_ylabel("samples (held-out half, 10-35 m)")
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "field_residuals.png"), dpi=100)
    plt.close(fig)

    # The inflection at the bottom of the first held-out dive: the pitch changes sign at depth.
    th = d["theta"]
    half = d["t"][-1] / 2
    idx = [i for i in range(1, len(th)) if th[i - 1] < 0 <= th[i] and d["t"][i] > half
           and d["depth"][i] > 20]
    i0 = idx[0] if idx else len(th) // 2
    z = (d["t"] > d["t"][i0] - 120) & (d["t"] < d["t"][i0] + 150)
    tz = d["t"][z] - d["t"][i0]
    fig, ax = plt.subplots(3, 1, figsize=(7, 7), sharex=True)
    ax[0].plot(tz, 180 / np.pi * th[z], "k", lw=1)
    ax[0].set_ylabel("pitch [deg]")
    ax[1].plot(tz, 100 * d["w_meas"][z], "k", lw=1.2, label="from pressure")
    ax[1].plot(tz, 100 * d["w_steady"][z], "C0", lw=1, label="steady state")
    ax[1].plot(tz, 100 * d["w_dynamic"][z], "C3", lw=1, label="dynamic")
    ax[1].set_ylabel("depth rate [cm/s]")
    ax[1].legend(fontsize=8)
    ax[2].plot(tz, 100 * d["U_steady"][z], "C0", lw=1, label="steady state")
    ax[2].plot(tz, 100 * d["U_dynamic"][z], "C3", lw=1, label="dynamic")
    ax[2].plot(tz, 100 * d["U_adcp"][z], "k", lw=1.2, label="ADCP (none on climbs)")
    ax[2].set_ylabel("speed [cm/s]")
    ax[2].set_xlabel(f"time from the inflection at {d['t'][i0] / 3600:.2f} h [s]")
    ax[2].legend(fontsize=8)
    fig.suptitle("Dive-to-climb inflection (held-out half)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "field_inflection.png"), dpi=100)
    plt.close(fig)


def markdown(r, lift):
    m = r["models"]

    def cm(s, k):
        return f"{100 * s[k]:.2f}"

    print("| model | C_d0 | V_g [L] | kappa [1e-10/Pa] | w RMS / bias [cm/s] | U RMS / bias [cm/s] |"
          " U RMS / bias, every ADCP profile [cm/s] | w RMS at inflections [cm/s] |")
    print("|---|---|---|---|---|---|---|---|")
    for name in ("steady", "dynamic"):
        s = m[name]
        p = s["parameters"]
        print(f"| {name} | {p['C_d0']:.4f} | {1000 * p['V_g']:.3f} | {1e10 * p['kappa']:.2f} | "
              f"{cm(s['test_w'], 'rms')} / {cm(s['test_w'], 'bias')} | "
              f"{cm(s['test_U'], 'rms')} / {cm(s['test_U'], 'bias')} | "
              f"{cm(s['test_U_all_adcp'], 'rms')} / {cm(s['test_U_all_adcp'], 'bias')} | "
              f"{cm(s['test_w_inflections'], 'rms')} |")
    dl = lift["models"]["dynamic"]
    cv = m.get("dynamic_cvode")
    if cv:
        print(f"| dynamic, CVODE (the RK4 fit's parameters) | | | | {cm(cv['test_w'], 'rms')} / "
              f"{cm(cv['test_w'], 'bias')} | {cm(cv['test_U'], 'rms')} / {cm(cv['test_U'], 'bias')}"
              f" | | {cm(cv['test_w_inflections'], 'rms')} |")
    print()
    print(f"Held-out half ({r['test_samples']} samples at 10-35 m; ADCP on "
          f"{m['dynamic']['test_U']['n']} of them). Dropped ADCP profile(s) [s from the start]: "
          f"{r['adcp_profiles_dropped']}. Targets (dynamic): U RMS <= 3 cm/s, |bias| <= 1 cm/s, "
          f"w RMS <= 2 cm/s. Fitting the lift factor too (`--fit lift_factor:0.5:2`) gives "
          f"lift_factor {dl['parameters']['lift_factor']:.3f} and U RMS / bias "
          f"{cm(dl['test_U'], 'rms')} / {cm(dl['test_U'], 'bias')} cm/s: the vertical speed does "
          f"not identify the lift.")
    print()
    print("![field series](figures/field/field_series.png)")
    print("![field residuals](figures/field/field_residuals.png)")
    print("![field inflection](figures/field/field_inflection.png)")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("calibrate", help="path of aug_calibrate")
    ap.add_argument("--figures", help="write the figures into this folder")
    ap.add_argument("--markdown", action="store_true", help="print the results section")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        series = os.path.join(tmp, "series.csv")
        _, r = run(a.calibrate, series)
        if a.figures:
            figures(read_series(series), a.figures)
    if a.markdown:
        _, lift = run(a.calibrate, extra=["--fit", "lift_factor:0.5:2", "--model", "dynamic"])
        markdown(r, lift)
    else:
        print(json.dumps(r, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

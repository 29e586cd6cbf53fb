#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The shipped scenarios' metrics against the stored reference (tests/apps/reference/).

Usage: check_reference_metrics.py AUG_SIM WORKDIR [--update]

Runs aug_sim on the three paper scenarios (cascade with RK4 and CVODE, the paper's law with its
step) and compares every metrics.csv row with the stored one: text columns exactly; numbers
within a relative 1e-6 or an absolute 1e-12 (settling times within one 1 ms sample), nan only
where the reference has nan. A given build reproduces the reference byte for byte; the tolerance
admits compiler and flag differences (e.g. the sanitizer build). A change of behaviour that is
intended regenerates the reference with --update (and says why in its commit).
"""
import csv
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "reference")
SCENARIOS = ["nominal", "disturbance", "parameter_variation"]
RUNS = {
    "cascade_rk4": ["--integrator", "rk4"],
    "cascade_cvode": ["--integrator", "cvode"],
    "paper_step_rk4": ["--structure", "paper", "--pitch-reference", "step", "--integrator", "rk4"],
}
REL, ABS, SETTLING_ABS = 1e-6, 1e-12, 1.5e-3


def close(name, got, want):
    if want in ("nan", "inf", "-inf") or got in ("nan", "inf", "-inf"):
        return got == want
    g, w = float(got), float(want)
    tol = SETTLING_ABS if name.endswith("settling_time") else max(ABS, REL * abs(w))
    return abs(g - w) <= tol


def main():
    sim, work = sys.argv[1], sys.argv[2]
    update = "--update" in sys.argv[3:]
    failures = []
    for run, options in RUNS.items():
        out = os.path.join(work, run)
        cmd = [sim, "--out", out] + options
        for s in SCENARIOS:
            cmd += ["--scenario", s]
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if rc.returncode not in (0, 1):
            failures.append(f"{run}: aug_sim exited {rc.returncode}: {rc.stderr}")
            continue
        got_path = os.path.join(out, "metrics.csv")
        ref_path = os.path.join(REFERENCE, run + ".csv")
        if update:
            os.makedirs(REFERENCE, exist_ok=True)
            with open(got_path) as src, open(ref_path, "w") as dst:
                dst.write(src.read())
            continue
        got = list(csv.DictReader(open(got_path)))
        want = list(csv.DictReader(open(ref_path)))
        if len(got) != len(want):
            failures.append(f"{run}: {len(got)} rows, reference has {len(want)}")
            continue
        for g, w in zip(got, want):
            if set(g) != set(w):
                failures.append(f"{run}: columns differ: {sorted(set(g) ^ set(w))}")
                break
            for name in w:
                numeric = name not in ("scenario", "structure", "controller", "integrator",
                                       "mode", "status", "reference")
                ok = close(name, g[name], w[name]) if numeric else g[name] == w[name]
                if not ok:
                    failures.append(f"{run} {w['scenario']}/{w['controller']} {name}: "
                                    f"{g[name]} (reference {w[name]})")
    if update:
        print("reference updated in", REFERENCE)
        return 0
    for f in failures:
        print("FAIL", f)
    print(f"{len(RUNS) * len(SCENARIOS) * 2 - len(failures)} passed, {len(failures)} failed"
          if not failures else f"{len(failures)} differences from the stored reference "
          "(intended? regenerate: check_reference_metrics.py AUG_SIM DIR --update)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""ctest apps_calibrate_field: aug_calibrate on the shipped Slocum record with the documented fit
(tools/field_validation.py FIT_ARGS) meets the held-out targets of docs/field-validation.md, is deterministic (two
runs print the same JSON but for the timings) and runs in under 30 s.

    check_calibration.py <aug_calibrate>
"""
import json
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import field_validation  # noqa: E402


def main():
    calibrate = sys.argv[1]
    start = time.monotonic()
    out1, r = field_validation.run(calibrate)
    seconds = time.monotonic() - start
    out2, _ = field_validation.run(calibrate)
    failures = []
    strip = lambda s: re.sub(r'"seconds": [0-9.]+', "", s)  # noqa: E731
    if strip(out1) != strip(out2):
        failures.append("two runs differ: the calibration is not deterministic")
    if seconds > 30:
        failures.append(f"the calibration took {seconds:.1f} s (limit 30 s)")
    d = r["models"]["dynamic"]
    s = r["models"]["steady"]
    checks = [
        ("dynamic held-out speed-through-water RMS [m/s]", d["test_U"]["rms"], 0.03),
        ("dynamic held-out speed-through-water |bias| [m/s]", abs(d["test_U"]["bias"]), 0.01),
        ("dynamic held-out vertical speed RMS [m/s]", d["test_w"]["rms"], 0.02),
        # the dynamic model must beat the steady one where the pitch reverses
        ("dynamic / steady vertical speed RMS at inflections",
         d["test_w_inflections"]["rms"] / s["test_w_inflections"]["rms"], 0.8),
    ]
    cv = r["models"].get("dynamic_cvode")
    if cv is not None:  # the other plant integrator agrees with RK4 at the fitted parameters
        checks.append(("|CVODE - RK4| held-out U RMS [m/s]",
                       abs(cv["test_U"]["rms"] - d["test_U"]["rms"]), 1e-4))
    for name, value, limit in checks:
        print(f"{name}: {value:.5g} (limit {limit})")
        if not value <= limit:
            failures.append(f"{name} = {value:.5g} above {limit}")
    if d["test_U"]["n"] < 1000 or r["test_samples"] < 2500:
        failures.append("too few held-out samples scored: " + json.dumps(d["test_U"]))
    if d["lm_info"] not in (1, 2, 3, 4):
        failures.append(f"Levenberg-Marquardt did not converge (info {d['lm_info']})")
    print(f"wall time of one calibration: {seconds:.2f} s")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Prints the benchmark results of scripts/bench.sh as one Markdown table, with the targets.

Usage: bench/report.py RESULTS_DIR   (kernels.json, sim.json: Google Benchmark JSON with
repetitions; aug_sim.json: hyperfine's export or bench/run_aug_sim.sh's own)
"""
import json
import os
import re
import sys

SCALE = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}

# (regex on the benchmark name, limit [s], text)
TARGETS = [
    (r"^controller_update/.*/double$", 1e-6, "< 1 us"),
    (r"^scenario/nominal/sampled/rk4/", 30e-3, "< 30 ms"),
    (r"^aug_sim end to end", 0.5, "< 0.5 s"),
]


def fmt(seconds):
    for unit, f in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6)):
        if seconds >= f:
            return "%.3g %s" % (seconds / f, unit)
    return "%.3g ns" % (seconds / 1e-9)


def load_benchmark(path):
    rows = {}
    if not os.path.exists(path):
        return rows
    for b in json.load(open(path))["benchmarks"]:
        name = b.get("run_name", b["name"])
        scale = SCALE[b.get("time_unit", "ns")]
        r = rows.setdefault(name, {"reps": b.get("repetitions", 1)})
        kind = b.get("aggregate_name", "single")
        if kind == "cv":
            r["cv"] = b["real_time"]  # a ratio, not a time
        else:
            r[kind] = b["real_time"] * scale
            if "per_sample" in b:
                r.setdefault("per_sample_" + kind, b["per_sample"])
    for r in rows.values():
        if "single" in r:
            r.setdefault("median", r["single"])
            r.setdefault("mean", r["single"])
    return rows


def load_e2e(path):
    if not os.path.exists(path):
        return {}
    res = json.load(open(path))["results"][0]
    t = res["times"]
    mean = res["mean"]
    return {"aug_sim end to end (--scenario nominal, 2 controllers, all CSV)": {
        "reps": len(t), "median": res["median"], "mean": mean, "stddev": res["stddev"],
        "cv": res["stddev"] / mean if mean else 0.0, "min": min(t), "max": max(t)}}


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "build-bench/bench-results"
    rows = {}
    for f in ("kernels.json", "sim.json"):
        rows.update(load_benchmark(os.path.join(d, f)))
    rows.update(load_e2e(os.path.join(d, "aug_sim.json")))
    print("| benchmark | median | mean +- stddev (cv) | reps | per sample | target |")
    print("|---|---|---|---|---|---|")
    for name, r in rows.items():
        spread = fmt(r["mean"])
        if "stddev" in r:
            spread += " +- %s (%.1f %%)" % (fmt(r["stddev"]), 100 * r.get("cv", 0.0))
        per = r.get("per_sample_median")
        target = ""
        for pattern, limit, text in TARGETS:
            if re.search(pattern, name):
                target = "%s: %s" % (text, "met" if r["median"] < limit else "MISSED")
        print("| %s | %s | %s | %d | %s | %s |" % (name, fmt(r["median"]), spread, r["reps"],
                                                  fmt(per) if per else "", target))


if __name__ == "__main__":
    main()

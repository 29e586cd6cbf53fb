#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""aug_mc end to end (docs/monte_carlo.md): usage: monte_carlo.py AUG_MC AUG_SIM SCRATCH SOURCE CASE.

Cases: jobs (J=1 vs J=2 byte-identical), shards (3 shards merged == unsharded), resume (an
interrupted journal is continued, done draws are not run again), refusals (bad input names the
key, exit 2), sim (aug_sim runs an [uncertainty] file as its nominal), success (the criterion).
Short runs (--duration) keep it fast; the draws are those of the shipped data/mc/robustness.toml.
"""
import os
import shutil
import socket
import subprocess
import sys

mc, sim, scratch, source, case = sys.argv[1:6]
tune = sys.argv[6] if len(sys.argv) > 6 else None
scenario = os.path.join(source, "data", "mc", "robustness.toml")
shutil.rmtree(scratch, ignore_errors=True)
os.makedirs(scratch)
base = ["--scenario", scenario, "--duration", "3", "--controller", "stw", "--controller", "vgstw"]


def run(args, rc=0):
    p = subprocess.run([mc] + args, capture_output=True, text=True)
    if p.returncode != rc:
        sys.exit(f"FAIL: aug_mc {' '.join(args)}: exit {p.returncode} (wanted {rc})\n{p.stderr}")
    return p


def read(path):
    with open(path, "rb") as f:
        return f.read()


def same(a, b):
    for f in ("mc_runs.csv", "mc_summary.csv"):
        if read(os.path.join(a, f)) != read(os.path.join(b, f)):
            sys.exit(f"FAIL: {a}/{f} differs from {b}/{f}")


def write(path, text):
    with open(path, "w") as f:
        f.write(text)


if case == "jobs":
    run(base + ["--draws", "12", "--seed", "7", "--jobs", "1", "--out", f"{scratch}/j1"])
    run(base + ["--draws", "12", "--seed", "7", "--jobs", "2", "--out", f"{scratch}/j2"])
    same(f"{scratch}/j1", f"{scratch}/j2")
    rows = read(f"{scratch}/j1/mc_runs.csv").decode().splitlines()
    assert len(rows) == 1 + 12 * 2, len(rows)
    assert [r.split(",")[0] for r in rows[1:]] == [str(k // 2) for k in range(24)], rows
    # Another seed draws other values.
    run(base + ["--draws", "12", "--seed", "8", "--jobs", "2", "--out", f"{scratch}/s8"])
    assert read(f"{scratch}/s8/mc_runs.csv") != read(f"{scratch}/j1/mc_runs.csv")
elif case == "shards":
    run(base + ["--draws", "10", "--seed", "3", "--out", f"{scratch}/all"])
    for i in range(3):
        run(base + ["--draws", "10", "--seed", "3", "--shard", f"{i}/3", "--out", f"{scratch}/s{i}"])
    run(["merge", f"{scratch}/s2", f"{scratch}/s0", f"{scratch}/s1", "--out", f"{scratch}/merged"])
    same(f"{scratch}/all", f"{scratch}/merged")
    p = run(["merge", f"{scratch}/s0", f"{scratch}/s1", "--out", f"{scratch}/m2"], rc=2)
    assert "shard 2/3 is missing" in p.stderr, p.stderr
    p = run(["merge", f"{scratch}/s0", f"{scratch}/s0", f"{scratch}/s1", "--out", f"{scratch}/m3"], rc=2)
    assert "both shard 0/3" in p.stderr, p.stderr
elif case == "resume":
    out = f"{scratch}/r"
    run(base + ["--draws", "6", "--seed", "5", "--out", f"{scratch}/full"])
    run(base + ["--draws", "6", "--seed", "5", "--out", out])
    # An interruption after draw 2: the journal holds draws 0..2 and half a row of draw 3.
    lines = read(f"{out}/mc_runs.csv").decode().splitlines(keepends=True)
    os.remove(f"{out}/mc_runs.csv")
    os.remove(f"{out}/mc_summary.csv")
    # Mark the done draws' reasons: a resumed run that ran them again would not keep the marks.
    reason_col = lines[0].split(",").index("reason")
    tagged = [lines[0]]
    for l in lines[1 : 1 + 3 * 2]:
        f = l.rstrip("\n").split(",")
        f[reason_col] = "done-before"
        tagged.append(",".join(f) + "\n")
    write(f"{out}/mc_runs.csv.journal", "".join(tagged) + lines[7][:20])
    run(base + ["--draws", "6", "--seed", "5", "--out", out, "--resume"])
    got = read(f"{out}/mc_runs.csv").decode().splitlines(keepends=True)
    assert got[:7] == tagged, "the done draws were run again"
    assert got[7:] == lines[7:], "the remaining draws differ from an uninterrupted run"
    # A finished folder resumed: nothing runs, the same files.
    run(base + ["--draws", "6", "--seed", "5", "--out", f"{scratch}/full", "--resume"])
    # Another seed refuses to resume it.
    p = run(base + ["--draws", "6", "--seed", "6", "--out", f"{scratch}/full", "--resume"], rc=1)
    assert "another run" in p.stderr, p.stderr
elif case == "refusals":
    def refuse(section, key, why, rc=2, extra=()):
        path = f"{scratch}/bad.toml"
        text = open(scenario).read()
        cut = text.index("[uncertainty.plant]")
        write(path, text[:cut] + section)
        p = run(["--scenario", path, "--draws", "2", "--out", f"{scratch}/o"] + list(extra), rc=rc)
        if key not in p.stderr or why not in p.stderr:
            sys.exit(f"FAIL: {section!r}: wanted {key!r} and {why!r} in: {p.stderr}")

    refuse('[uncertainty.plant]\nK_Q = { lo = 0.7, hi = 1.3 }\n', "uncertainty.plant.K_Q",
           "unknown parameter 'K_Q'")
    refuse('[uncertainty.wind]\nspeed = { lo = 1, hi = 2 }\n', "uncertainty.wind", "unknown key")
    refuse('[uncertainty.plant]\nhydro = { lo = 1.3, hi = 0.7, scale = "factor" }\n',
           "uncertainty.plant.hydro.hi", "must be >= lo")
    refuse('[uncertainty.disturbance]\na1 = { distribution = "normal", mean = 5, sigma = -1 }\n',
           "uncertainty.disturbance.a1.sigma", "must be >= 0")
    refuse('[uncertainty.disturbance]\nomega = { distribution = "log_uniform", lo = 0, hi = 5 }\n',
           "uncertainty.disturbance.omega.lo", "lo > 0")
    refuse('[uncertainty.disturbance]\nomega = { distribution = "gamma", lo = 1, hi = 5 }\n',
           "uncertainty.disturbance.omega.distribution", "not one of")
    refuse('[uncertainty.disturbance]\nomega = { lo = 1, hi = 5, sigma = 1 }\n',
           "uncertainty.disturbance.omega.sigma", "only with a normal")
    refuse('[success]\ntheta_sse_max_deg = -1\n', "success.theta_sse_max_deg", "must be > 0")
    p = run(base + ["--draws", "0", "--out", f"{scratch}/o"], rc=2)
    assert "--draws must be >= 1" in p.stderr, p.stderr
    p = run(base + ["--draws", "4", "--shard", "3/3", "--out", f"{scratch}/o"], rc=2)
    assert "--shard 3/3: i must be < n" in p.stderr, p.stderr
    p = run(base + ["--draws", "4", "--shard", "x", "--out", f"{scratch}/o"], rc=2)
    assert "--shard must be i/n" in p.stderr, p.stderr
    p = run(base + ["--draws", "4", "--controller", "pid", "--out", f"{scratch}/o"], rc=2)
    assert "'pid' is not a controller" in p.stderr, p.stderr
    write(f"{scratch}/file", "x")
    p = run(base + ["--draws", "1", "--out", f"{scratch}/file"], rc=1)
    assert "cannot be created" in p.stderr or "not a directory" in p.stderr, p.stderr
elif case == "sim":
    p = subprocess.run([sim, "--scenario", scenario, "--duration", "2", "--controller", "stw",
                        "--out", f"{scratch}/sim"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
elif case == "success":
    # The criterion moves the success rate: a bound no run meets gives 0 successes.
    path = f"{scratch}/strict.toml"
    text = open(scenario).read().replace("theta_sse_max_deg = 0.1", "theta_sse_max_deg = 1e-12")
    write(path, text)
    run(["--scenario", path, "--draws", "4", "--duration", "3", "--controller", "stw",
         "--out", f"{scratch}/strict"])
    summary = read(f"{scratch}/strict/mc_summary.csv").decode().splitlines()
    assert summary[1].startswith("stw,success_rate,4,0,0,"), summary[1]
    # A trace temporary left by a killed run (a dead pid on this host) is removed, and named.
    dead = subprocess.Popen(["true"])
    dead.wait()
    host = "".join(c if c.isascii() and (c.isalnum() or c in ".-") else "-"
                   for c in socket.gethostname())[:64] or "unknown-host"
    stale = f"{scratch}/loose/traces/draw0_stw.csv.{dead.pid}@{host}.abcdef.partial"
    os.makedirs(os.path.dirname(stale))
    write(stale, "x\n")
    p = run(["--scenario", scenario, "--draws", "4", "--duration", "30", "--controller", "stw",
             "--keep-traces", "failures", "--out", f"{scratch}/loose"])
    assert "note: removed " + stale in p.stderr, p.stderr
    rows = read(f"{scratch}/loose/mc_runs.csv").decode().splitlines()
    assert any(r.split(",")[11] == "1" for r in rows[1:]), rows
    # --keep-traces failures: a trace for each failed run, none for a success.
    failed = sorted(f"draw{r.split(',')[0]}_stw.csv" for r in rows[1:] if r.split(",")[11] == "0")
    assert sorted(os.listdir(f"{scratch}/loose/traces")) == failed, (failed, os.listdir(f"{scratch}/loose/traces"))
elif case == "tune":
    # A tiny tuning: 2 training draws, 4 evaluations, 3 s runs; the tuned file flies in aug_sim.
    text = open(scenario).read()
    small = text.replace("training_draws = 16", "training_draws = 2").replace(
        "holdout_draws = 200", "holdout_draws = 2")
    write(f"{scratch}/t.toml", small)
    for alg in ("bobyqa", "sbplx"):
        p = subprocess.run([tune, "--scenario", f"{scratch}/t.toml", "--duration", "3", "--jobs", "2",
                            "--max-evaluations", "4", "--algorithm", alg, "--out", f"{scratch}/{alg}"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
        report = open(f"{scratch}/{alg}/tune_report.md").read()
        assert f"Algorithm {alg}, 4 cost evaluations" in report, report
        assert "| **cost** |" in report and "| **success rate** |" in report, report
        conv = open(f"{scratch}/{alg}/tune_convergence.csv").read().splitlines()
        assert conv[0] == "evaluation,cost,best,c1,c_r,filter_omega,k_xi" and len(conv) == 5, conv
        p = subprocess.run([sim, "--scenario", f"{scratch}/{alg}/t_tuned.toml", "--duration", "2",
                            "--controller", "stw", "--out", f"{scratch}/{alg}/sim"],
                           capture_output=True, text=True)
        assert p.returncode == 0, p.stderr
    # A bound that excludes the start value (c1 = 0.8) is refused naming the key.
    write(f"{scratch}/bad.toml", small.replace("c1 = { lo = 0.2, hi = 2.0", "c1 = { lo = 1.0, hi = 2.0"))
    p = subprocess.run([tune, "--scenario", f"{scratch}/bad.toml", "--out", f"{scratch}/bad"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "tune.gains.c1.lo" in p.stderr and "excludes the start value 0.8" in p.stderr, p.stderr
    write(f"{scratch}/bad.toml", small.replace("k_xi = {", "outer.k9 = { lo = 1, hi = 2 }\nk_xi = {"))
    p = subprocess.run([tune, "--scenario", f"{scratch}/bad.toml", "--out", f"{scratch}/bad"],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "outer.k9" in p.stderr and "not a gain" in p.stderr, p.stderr
else:
    sys.exit(f"unknown case {case}")
shutil.rmtree(scratch, ignore_errors=True)
print(f"monte_carlo {case}: ok")

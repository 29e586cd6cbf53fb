#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""End-to-end reliability checks of aug_sim, one CASE per ctest:
    reliability.py <aug_sim> <scratch dir> <fixtures dir> <case>
Exit 0 pass, 1 fail, 77 skipped (e.g. no permission to mount a tmpfs)."""
import os
import shutil
import signal
import subprocess
import sys
import time

SIM, WORK, FIXTURES, CASE = sys.argv[1:5]
SKIP = 77


def fail(msg):
    print(f"{CASE}: FAIL: {msg}")
    sys.exit(1)


def run(*args, rc=None, timeout=300):
    p = subprocess.run([SIM, *args], capture_output=True, text=True, timeout=timeout)
    if rc is not None and p.returncode != rc:
        fail(f"aug_sim {' '.join(args)}: exit {p.returncode}, expected {rc}\n"
             f"--- stdout:\n{p.stdout}\n--- stderr:\n{p.stderr}")
    return p


def expect(text, *parts):
    for part in parts:
        if part not in text:
            fail(f"expected {part!r} in:\n{text}")


def files(d):
    return sorted(os.listdir(d)) if os.path.isdir(d) else []


def no_partial(d):
    left = [f for f in files(d) if ".partial" in f or f.startswith(".aug_sim")]
    if left:
        fail(f"leftover temporaries in {d}: {left}")


def minimal(extra="", name="minimal", folder=None):
    folder = folder or WORK
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(FIXTURES, "minimal.toml")) as f:
        # deep enough that the long runs below stay submerged (the surface is an envelope limit)
        text = f.read().replace("glide_angle = -25.0\n", "glide_angle = -25.0\ndepth = 500.0\n", 1)
    path = os.path.join(folder, name + ".toml")
    with open(path, "w") as f:
        f.write(extra + text if extra.startswith("#top\n") else text + extra)
    return path


def start_long_run(out, stream):
    """A long run that stays submerged (minimal() starts it at 500 m), returned once its temporary
    exists in out: still running when the caller signals it."""
    scenario = minimal(name="nominal", folder=os.path.join(WORK, "in"))
    p = subprocess.Popen([SIM, "--scenario", scenario, "--structure", "paper", "--controller",
                          "stw", "--duration", "20000", "--thin", "100", "--out", out],
                         stdout=stream, stderr=stream)
    deadline = time.time() + 60
    while not any(f.endswith(".partial") for f in files(out)):
        if p.poll() is not None or time.time() > deadline:
            p.kill()
            fail("no temporary appeared (the run ended or took too long to start)")
        time.sleep(0.01)
    return p


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
out = os.path.join(WORK, "out")

if CASE == "too_big":
    # Refused up front with the numbers and the fix; nothing is written; quick.
    t0 = time.time()
    # At the default 10 Hz recording and at every sample.
    p = run("--scenario", "nominal", "--duration", "1e6", "--out", out, rc=2)
    expect(p.stderr, "nominal.toml", "1e+07 rows", "--thin 100)", "beyond the limit of 2 GB",
           "use --thin ")
    p = run("--scenario", "nominal", "--duration", "1e6", "--thin", "1", "--out", out, rc=2)
    expect(p.stderr, "nominal.toml", "1e+09 rows", "GB", "beyond the limit of 2 GB",
           "use --thin ")
    p = run("--scenario", "nominal", "--duration", "1e7", "--out", out, rc=2)
    expect(p.stderr, "sample_time = 0.001: too many samples for the duration")
    # The suggested --thin is enough to pass the check (exercised on a short-sample run).
    p = run("--scenario", "nominal", "--duration", "3000", "--thin", "1", "--out", out, rc=2)
    expect(p.stderr, "use --thin 2 ")
    if files(out):
        fail(f"files written despite the refusal: {files(out)}")
    if time.time() - t0 > 20:
        fail("the refusal was not up front")
    p = run("--scenario", minimal("#top\nrk4_substeps = 1e6\n"), "--out", out, rc=2)
    expect(p.stderr, "key 'rk4_substeps'", "must be a whole number 1..1000, got 1e+06")

elif CASE == "same_stem":
    a = minimal(name="x", folder=os.path.join(WORK, "a"))
    b = minimal(name="x", folder=os.path.join(WORK, "b"))
    p = run("--scenario", a, "--scenario", b, "--out", out, rc=2)
    expect(p.stderr, a, b, "would both write x_stw.csv")
    p = run("--scenario", a, "--scenario", a, "--out", out, rc=2)
    expect(p.stderr, a + " is given twice")
    # Different stems whose trace names collide: x_y + stw and x + y_stw.
    c = minimal(name="x_y", folder=os.path.join(WORK, "c"))
    d = minimal(name="x", folder=os.path.join(WORK, "d"))
    with open(d) as f:
        t = f.read().replace("[controllers.stw", "[controllers.y_stw")
    with open(d, "w") as f:
        f.write(t)
    p = run("--scenario", c, "--scenario", d, "--out", out, rc=2)
    expect(p.stderr, c, d, "would both write x_y_stw.csv")
    if files(out):
        fail(f"files written despite the refusal: {files(out)}")

elif CASE == "late_event":
    f = minimal("\n[[events]]\nt = 100.0\nhydro_factor = 0.5\n")
    p = run("--scenario", f, "--out", out, rc=0)
    expect(p.stderr, "warning", f, "events[0].t' = 100 s is after the end of the run "
           "(duration 0.2 s): the event never happens")
    p = run("--scenario", f, "--duration", "200", "--thin", "100", "--out", out, rc=0)
    if "warning" in p.stderr:
        fail(f"warned although the event happens: {p.stderr}")

elif CASE == "messages":
    # mode / integrator: each named where it was set.
    f = minimal("#top\nmode = \"continuous\"\nintegrator = \"cvode\"\n")
    p = run("--scenario", f, "--out", out, rc=2)
    expect(p.stderr, f + ": key 'mode' = \"continuous\" with key 'integrator' = \"cvode\"")
    g = minimal("#top\nintegrator = \"cvode\"\n", name="cv")
    p = run("--scenario", g, "--mode", "continuous", "--out", out, rc=2)
    expect(p.stderr, g + ": --mode continuous with key 'integrator' = \"cvode\"")
    p = run("--scenario", minimal(), "--mode", "continuous", "--integrator", "cvode", "--out", out,
            rc=2)
    expect(p.stderr, "--mode continuous with --integrator cvode")
    # A directory, a device, deep nesting: refused (exit 2), never a crash.
    os.makedirs(os.path.join(WORK, "dir.toml"))
    p = run("--scenario", os.path.join(WORK, "dir.toml"), "--out", out, rc=2)
    expect(p.stderr, "dir.toml: is a directory")
    deep = minimal("\n" + ".".join(["a"] * 50000) + " = 1\n", name="deep")
    p = run("--scenario", deep, "--out", out, rc=2)
    expect(p.stderr, "deep.toml: line", "refused before parsing")
    p = run("--scenario", minimal("\n[cvode]\nmax_steps = 1e19\n", name="ms"), "--out", out, rc=2)
    expect(p.stderr, "key 'cvode.max_steps'", "got 1e+19")
    p = run("--scenario", minimal("", name="sp").replace("", ""), "--out", out, rc=0)
    for table in ("initial", "reference"):
        with open(os.path.join(FIXTURES, "minimal.toml")) as fh:
            text = fh.read().replace(f"[{table}]\n", f"[{table}]\nspeed = 1e308\n")
        path = os.path.join(WORK, f"speed_{table}.toml")
        with open(path, "w") as fh:
            fh.write(text)
        p = run("--scenario", path, "--out", out, rc=2)
        expect(p.stderr, f"key '{table}.speed'", "valid range 0 < V <= 5 m/s")

elif CASE == "hostile":
    # Variants a hostile user tries: each refused (exit 2) with a short
    # message naming the option or key and the value as written; nothing written; no hang.
    f = minimal()
    long_name = "a" * 100000
    p = run("--scenario", long_name, "--out", out, rc=2, timeout=30)
    expect(p.stderr, "--scenario 'aaaa", "(100000 characters)", "File name too long")
    if len(p.stderr) > 1000:
        fail(f"a {len(p.stderr)}-character message for a long name")
    p = run("--scenario", "a" * 300 + ".toml", "--out", out, rc=2, timeout=30)
    expect(p.stderr, "(305 characters): File name too long")
    p = run("--scenario", "a\nb\x01", "--out", out, rc=2)
    expect(p.stderr, "unknown scenario 'a\\nb\\x01' (known:")
    p = run("--scenario", f, "--controller", "c\nd", "--out", out, rc=2)
    expect(p.stderr, "has no controller 'c\\nd'")
    with open(os.path.join(WORK, "a_file"), "w") as fh:
        fh.write("x\n")
    for target in (os.path.join(WORK, "a_file"), os.path.join(WORK, "a_file", "sub")):
        p = run("--scenario", f, "--out", target, rc=2)
        expect(p.stderr, f"output folder {target} cannot be created: Not a directory")
    fifo = os.path.join(WORK, "fifo.toml")
    os.mkfifo(fifo)
    for path in (fifo, "/dev/zero", "/dev/null"):
        p = run("--scenario", path, "--out", out, rc=2, timeout=30)
        expect(p.stderr, f"{path}: not a regular file")
    for option in ("--duration", "--sample-time", "--outer-sample-time"):
        for v in ("nan", "-inf", "0", "-1e308"):
            p = run("--scenario", f, option, v, "--out", out, rc=2)
            expect(p.stderr, f"aug_sim: {option} {v}: must be a finite number > 0")
    p = run("--scenario", minimal("#top\nouter_sample_time = 1e308\n", name="ost"), "--out", out,
            rc=2)
    expect(p.stderr, "key 'outer_sample_time'", "sample_time (0.001 s), got 1e+308 s")
    p = run("--scenario", f, "--outer-sample-time", "1e-9", "--out", out, rc=2)
    expect(p.stderr, "outer sample time 1e-09 s (--outer-sample-time) must be a whole multiple "
           ">= 1 of the sample time 0.001 s (key 'sample_time')")
    with open(os.path.join(FIXTURES, "minimal.toml")) as fh:
        text = fh.read().replace("[initial]\n", "[initial]\ndepth = 1e308\n")
    deep = os.path.join(WORK, "deep_start.toml")
    with open(deep, "w") as fh:
        fh.write(text)
    p = run("--scenario", deep, "--out", out, rc=2)
    expect(p.stderr, "key 'initial.depth'", "must be <= 11000 m")
    stem = "s" * 240
    p = run("--scenario", minimal(name=stem), "--out", out, rc=2)
    expect(p.stderr, "the trace name 'sss", "is too long: its 248 characters and its temporary's suffix of",
           "exceed the 255 of a file name")
    if files(out):
        fail(f"files written despite the refusals: {files(out)}")

elif CASE in ("sigint", "sigterm"):
    sig, want = (signal.SIGINT, 130) if CASE == "sigint" else (signal.SIGTERM, 143)
    os.makedirs(out)
    good = os.path.join(out, "nominal_stw.csv")
    with open(good, "w") as fh:
        fh.write("a previous good file\n")
    p = start_long_run(out, subprocess.PIPE)
    time.sleep(0.2)  # well inside the trace
    p.send_signal(sig)
    try:
        rc = p.wait(timeout=30)
    except subprocess.TimeoutExpired:
        p.kill()
        fail("aug_sim did not stop on the signal")
    if rc != want:
        fail(f"exit {rc} after {sig.name}, expected {want}")
    no_partial(out)
    with open(good) as fh:
        if fh.read() != "a previous good file\n":
            fail("the previous good file was changed")
    if files(out) != ["nominal_stw.csv"]:
        fail(f"unexpected files: {files(out)}")

elif CASE == "concurrent":
    # Two processes writing the same files into one folder: each final file is one complete run
    # (the last to finish), never a mixture; both exit 0.
    refs = {}
    for thin in ("1", "3"):
        d = os.path.join(WORK, "ref" + thin)
        run("--scenario", "nominal", "--structure", "paper", "--controller", "stw", "--thin",
            thin, "--out", d, rc=0)
        refs[thin] = {n: open(os.path.join(d, n), "rb").read() for n in files(d)}
    for attempt in range(3):
        shutil.rmtree(out, ignore_errors=True)
        procs = [subprocess.Popen([SIM, "--scenario", "nominal", "--structure", "paper",
                                   "--controller", "stw", "--thin", thin, "--out", out],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                 for thin in ("1", "3")]
        for q in procs:
            _, err = q.communicate(timeout=300)
            if q.returncode != 0:
                fail(f"a concurrent run exited {q.returncode}: {err.decode()}")
        no_partial(out)
        for n in ("nominal_stw.csv", "metrics.csv"):
            got = open(os.path.join(out, n), "rb").read()
            if got not in (refs["1"][n], refs["3"][n]):
                fail(f"attempt {attempt}: {n} is neither complete run ({len(got)} bytes)")

elif CASE == "full_disk":
    if os.geteuid() != 0 or not shutil.which("mount"):
        print("full_disk: skipped (needs root to mount a tmpfs)")
        sys.exit(SKIP)
    mnt = os.path.join(WORK, "mnt")
    os.makedirs(mnt)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", mnt]).returncode != 0:
        print("full_disk: skipped (mount -t tmpfs refused)")
        sys.exit(SKIP)
    try:
        p = run("--scenario", "nominal", "--structure", "paper", "--controller", "stw", "--out",
                mnt, rc=1)
        expect(p.stderr, "nominal_stw.csv", "No space left on device")
        no_partial(mnt)
        if files(mnt):
            fail(f"files left on the full disk: {files(mnt)}")
    finally:
        subprocess.run(["umount", mnt])
elif CASE == "sigkill":
    # SIGKILL cannot be caught: its temporary stays, and the next run into the folder removes it
    # (and only such files: never one of a live process or another host, nor a finished file).
    os.makedirs(out)
    p = start_long_run(out, subprocess.DEVNULL)
    p.send_signal(signal.SIGKILL)
    p.wait(timeout=30)
    killed = [f for f in files(out) if f.endswith(".partial")]
    if len(killed) != 1 or f".{p.pid}@" not in killed[0]:
        fail(f"expected one temporary of the killed pid {p.pid}: {files(out)}")
    host = killed[0].split("@", 1)[1].rsplit(".", 2)[0]
    sleeper = subprocess.Popen(["sleep", "120"])  # a live process on this host
    keep = [f"nominal_stw.csv.{sleeper.pid}@{host}.abcdef.partial",   # a live writer
            f"nominal_stw.csv.{p.pid}@not-{host}.abcdef.partial",    # another host's
            "nominal_stw.csv.abcdef.partial",                         # not aug's pattern
            f"notes.{p.pid}@{host}.abcdef.partial.txt"]
    try:
        for f in keep:
            with open(os.path.join(out, f), "w") as fh:
                fh.write("x\n")
        q = run("--scenario", minimal(name="short"), "--controller", "stw", "--out", out, rc=0)
    finally:
        sleeper.kill()
        sleeper.wait()
    expect(q.stderr, "note: removed " + os.path.join(out, killed[0]))
    want = sorted(keep + ["metrics.csv", "short_stw.csv"])
    if files(out) != want:
        fail(f"after the next run: {files(out)}, expected {want}")
else:
    fail("unknown case")
print(f"{CASE}: ok")

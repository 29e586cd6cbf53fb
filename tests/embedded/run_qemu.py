#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""ctest embedded_qemu: the closed-loop image (firmware/closed_loop.cpp) run on an emulated
Cortex-M4F (QEMU mps2-an386, semihosting output, -icount shift=0), compared with the host build
of the same source; prints the instructions per control update.

    run_qemu.py <image.elf> <host program> [--qemu qemu-system-arm] [--timeout 300]

Exit 0: both ran, same samples, every printed command and state within the tolerance below;
77: qemu-system-arm is missing (ctest: skipped); 1: anything else.

Tolerance. Both builds do the same IEEE-754 single-precision operations in the same order:
-ffp-contract=off on both (no fused multiply-add on one side only), EIGEN_DONT_VECTORIZE on both
(no SIMD reordering of Eigen's sums), no -ffast-math. What differs is the maths library: glibc's
sinf/cosf/atan2f/hypotf on the host, newlib's on the target, each within about one ulp, so
the first control output can already differ in its last bits, and the closed loop carries that
on. Each printed quantity q of a structure must satisfy |q_target - q_host| <= 1e-3 * max|q_host|
over that structure's run (measured: <= 5e-5 of the range for w1, <= 1.3e-5 for r_p1: a 20x
margin); the fault flags must be identical.

Instructions. Under -icount shift=0 QEMU executes one instruction per nanosecond of virtual
time, and the SysTick (the 25 MHz system clock of mps2-an386) ticks once every 40 instructions;
the image times a loop of known length ("C <instructions> <ticks>") to measure the ratio in the
same run (the counts use the measured ratio), and each update ("T <structure> <updates> <ticks> <max ticks>"). Instructions, not
Cortex-M4 cycles: a real core adds wait states, multi-cycle divides and square roots.
"""

import shutil
import struct
import subprocess
import sys

REL_TOL = 1e-3
FIELDS = ["w1", "u_b", "theta", "omega2", "r_p1", "m_b"]


def parse(text, who):
    samples, timing, calib = {}, {}, None
    for line in text.splitlines():
        f = line.split()
        if not f:
            continue
        if f[0] == "S" and len(f) == 10:
            vals = [struct.unpack(">f", bytes.fromhex(h))[0] for h in f[3:9]]
            samples[(f[1], int(f[2]))] = (vals, f[9])
        elif f[0] == "T" and len(f) == 5:
            timing[f[1]] = (int(f[2]), int(f[3]), int(f[4]))
        elif f[0] == "C" and len(f) == 4:
            calib = (int(f[1]), int(f[2]))
        elif f[0] == "E":
            sys.exit(f"{who}: start-up refused: {line}")
        elif f[0] == "fault:":
            sys.exit(f"{who}: {line}")
    return samples, timing, calib


def main():
    args = sys.argv[1:]
    qemu, timeout = "qemu-system-arm", 300.0
    pos = []
    i = 0
    while i < len(args):
        if args[i] in ("--qemu", "--timeout") and i + 1 < len(args):
            if args[i] == "--qemu":
                qemu = args[i + 1]
            else:
                timeout = float(args[i + 1])
            i += 2
        else:
            pos.append(args[i])
            i += 1
    if len(pos) != 2:
        sys.exit(__doc__)
    image, host = pos
    if shutil.which(qemu) is None:
        print(f"QEMU SKIPPED: {qemu} not found (bash scripts/install-deps.sh --embedded)")
        return 77

    cmd = [qemu, "-M", "mps2-an386", "-nographic", "-monitor", "none", "-serial", "none",
           "-semihosting-config", "enable=on,target=native", "-icount", "shift=0",
           "-kernel", image]
    try:
        run = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        sys.exit(f"the emulated image did not finish within {timeout:.0f} s: {' '.join(cmd)}")
    target_out = run.stdout + run.stderr  # QEMU writes semihosting output to stderr
    if run.returncode != 0:
        sys.exit(f"the emulated image failed (exit {run.returncode}):\n{target_out[-2000:]}")
    host_run = subprocess.run([host], capture_output=True, text=True, timeout=timeout)
    if host_run.returncode != 0:
        sys.exit(f"the host build failed (exit {host_run.returncode}):\n{host_run.stdout[-2000:]}"
                 f"{host_run.stderr[-2000:]}")

    tq, timing, calib = parse(target_out, "target")
    th, _, _ = parse(host_run.stdout, "host")
    if not th or set(tq) != set(th):
        sys.exit(f"different samples: target {len(tq)}, host {len(th)}, "
                 f"only on the target {sorted(set(tq) - set(th))[:5]}, "
                 f"only on the host {sorted(set(th) - set(tq))[:5]}")
    failed = False
    for st in sorted({k[0] for k in th}):
        keys = sorted(k for k in th if k[0] == st)
        identical = sum(th[k] == tq[k] for k in keys)
        print(f"{st}: {len(keys)} printed samples, {identical} bit-identical to the host")
        for i, name in enumerate(FIELDS):
            scale = max(abs(th[k][0][i]) for k in keys)
            worst = max(keys, key=lambda k: abs(tq[k][0][i] - th[k][0][i]))
            diff = abs(tq[worst][0][i] - th[worst][0][i])
            ok = diff <= REL_TOL * scale
            failed = failed or not ok
            print(f"  {name:7s} max |target - host| {diff:.3g} (sample {worst[1]}), "
                  f"{diff / scale if scale else 0.0:.2g} of its range {scale:.3g}"
                  f"{'' if ok else '  > tolerance ' + str(REL_TOL)}")
        flags = [k for k in keys if th[k][1] != tq[k][1]]
        if flags:
            failed = True
            print(f"  fault flags differ at samples {[k[1] for k in flags[:5]]}")

    if calib is None or not timing:
        sys.exit("the image printed no counter calibration or timing")
    insns, ticks = calib
    if ticks <= 0:
        sys.exit("the SysTick did not advance during the calibration loop: no instruction count")
    per_tick = insns / ticks
    print(f"counter: {insns} instructions in {ticks} SysTick ticks = {per_tick:.3f} instructions "
          f"per tick (QEMU -icount shift=0, 25 MHz SysTick: 40 expected)")
    if abs(per_tick - 40.0) > 0.1:  # the counts below use the measured ratio all the same
        print("  note: not 40 instructions per tick (another QEMU's SysTick clock?)")
    for st, (n, total, worst) in sorted(timing.items()):
        print(f"instructions per update, {st}: {total * per_tick / n:.0f} mean, "
              f"<= {worst * per_tick:.0f} max (+-{per_tick:.0f}), over {n} updates")
    if failed:
        print("FAILED: the emulated target and the host build disagree")
        return 1
    print(f"the emulated Cortex-M4F and the host agree to {REL_TOL} of each quantity's range")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Tests for tools/plot_traces.py: runs the tool on synthetic aug_sim output and on broken input.

Run directly (/usr/bin/python3 tests/tools/test_plot_traces.py) or through CTest (tools_plot_traces).
"""

import csv
import importlib.util
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.normpath(os.path.join(HERE, "..", "..", "tools", "plot_traces.py"))
PYTHON = sys.executable or "/usr/bin/python3"

HEADER = ("t,theta,omega2,v1,v3,r_p1,r_p1_dot,m_b,x,z,m_em,alpha,xi,V,theta_ref,m_em_ref,"
          "w1,u_b,delta1,delta2,s1,s2,z1,z2").split(",")
METRICS_HEADER = ("scenario,controller,integrator,status,t_end,theta_settling_time,theta_sse,"
                  "m_em_settling_time,m_em_sse,s1_band,s2_band,iae_theta,w1_total_variation,"
                  "u_b_total_variation").split(",")
TOPICS = ("pitch_buoyancy", "commands", "sliding", "internal", "glide_path")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
DEG = math.pi / 180.0


def synthetic_rows(n=200, dt=0.1, tau=2.0, chatter=1e-3, t_stop=None, bad_rows=False):
    """A plausible trace: theta from -25 deg to +23 deg, m_em switching sign, decaying s."""
    rows = []
    x = z = 0.0
    for k in range(n):
        t = k * dt
        if t_stop is not None and t > t_stop + 1e-9:
            break
        e = math.exp(-t / tau)
        theta_ref, m_em_ref = 23.0 * DEG, -0.05
        theta = theta_ref + (-25.0 * DEG - theta_ref) * e * math.cos(1.5 * t)
        omega2 = -(-25.0 * DEG - theta_ref) * e * (math.cos(1.5 * t) / tau + 1.5 * math.sin(1.5 * t))
        m_em = m_em_ref + 0.1 * math.exp(-5.0 * t)
        V = 0.3 + 0.1 * e * math.sin(3.0 * t)
        alpha = 2.0 * DEG * (1 - 2 * e)
        xi = theta - alpha
        v1, v3 = V * math.cos(alpha), V * math.sin(alpha)
        x += V * math.cos(xi) * dt
        z += -V * math.sin(xi) * dt
        sgn = 1.0 if k % 2 else -1.0
        s1 = 1.4 * (theta - theta_ref) + omega2 + chatter * sgn
        s2 = m_em - m_em_ref + 0.1 * chatter * sgn
        w1 = 10.0 * e * math.sin(14.7 * t) + 20.0 * chatter * sgn
        u_b = -0.5 * math.exp(-5.0 * t) + 0.01 * chatter * sgn
        r_p1 = 0.02 + 0.15 * e * math.sin(14.7 * t)
        r_p1_dot = 0.15 * 14.7 * e * math.cos(14.7 * t)
        values = dict(t=t, theta=theta, omega2=omega2, v1=v1, v3=v3, r_p1=r_p1, r_p1_dot=r_p1_dot,
                      m_b=1.0 + m_em, x=x, z=z, m_em=m_em, alpha=alpha, xi=xi, V=V,
                      theta_ref=theta_ref, m_em_ref=m_em_ref, w1=w1, u_b=u_b,
                      delta1=5 * theta * math.sin(math.pi * t), delta2=0.0, s1=s1, s2=s2,
                      z1=0.1 * e, z2=0.0)
        rows.append([repr(values[c]) for c in HEADER])
    if bad_rows:  # non-finite values must be tolerated (skipped when plotting)
        rows[10][HEADER.index("w1")] = "nan"
        rows[11][HEADER.index("s1")] = "inf"
        rows[12][HEADER.index("V")] = "-inf"
    return rows


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)


def metrics_row(scenario, controller, status, t_end, extra=()):
    return [scenario, controller, "rk4", status, repr(t_end), "8.1", "1e-4", "0.7", "1e-6",
            "5e-5" if controller == "vgstw" else "5e-3", "1e-2", "3.2", "120.5", "0.9"] + list(extra)


def make_dir(root, scenario="nominal"):
    """Two traces (STW leaves the envelope at t = 12.3 s, its trace ends there) + metrics.csv."""
    write_csv(os.path.join(root, f"{scenario}_vgstw.csv"), HEADER,
              synthetic_rows(200, chatter=5e-5, bad_rows=True))
    write_csv(os.path.join(root, f"{scenario}_stw.csv"), HEADER,
              synthetic_rows(200, chatter=5e-3, t_stop=12.3))
    write_csv(os.path.join(root, "metrics.csv"), METRICS_HEADER, [
        metrics_row(scenario, "stw", "envelope: v1 <= 0 at t=12.3", 12.3),
        metrics_row(scenario, "vgstw", "ok", 19.9),
    ])
    return root


def run_tool(*args, env=None):
    p = subprocess.run([PYTHON, TOOL, *args], capture_output=True, text=True, env=env, timeout=300)
    return p.returncode, p.stdout, p.stderr


def load_tool_module():
    spec = importlib.util.spec_from_file_location("plot_traces", TOOL)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


class PlotTracesTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="aug_plot_test_")
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def assertCleanError(self, rc, err, code, *needles):
        self.assertEqual(rc, code, f"exit status {rc}, expected {code}; stderr:\n{err}")
        self.assertNotIn("Traceback", err)
        for n in needles:
            self.assertIn(n, err)

    def assertValidPng(self, path):
        self.assertTrue(os.path.isfile(path), f"{path} not written")
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE, f"{path}: not a PNG")
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.image as mpimg
        img = mpimg.imread(path)
        self.assertEqual(img.ndim, 3)
        self.assertGreater(img.shape[0], 200)
        self.assertGreater(img.shape[1], 200)
        self.assertGreater(float(img[..., :3].std()), 0.01, f"{path}: blank image")

    # --- the normal case ----------------------------------------------------------------------
    def test_writes_all_figures(self):
        d = os.path.join(self.tmp, "sim out")  # a space in the path must not matter
        os.makedirs(d)
        make_dir(d, "nominal")
        rc, out, err = run_tool(d)
        self.assertEqual(rc, 0, err)
        self.assertNotIn("Traceback", err)
        figdir = os.path.join(d, "figures")
        written = [l.strip() for l in out.splitlines() if l.strip()]
        expected = [os.path.join(figdir, f"nominal_{t}.png") for t in TOPICS]
        self.assertEqual(sorted(written), sorted(expected), "printed paths")
        for p in expected:
            self.assertValidPng(p)

    def test_pilot_units(self):
        d = make_dir(self.tmp, "nominal")
        rc, out, err = run_tool(d, "--pilot-units")
        self.assertEqual(rc, 0, err)
        for t in TOPICS:
            self.assertValidPng(os.path.join(d, "figures", f"nominal_{t}.png"))
        # The conversion: cm^3 buoyant positive at the trace's rho (else 1025), mm.
        mod = load_tool_module()
        import numpy as np

        class Run:
            pass
        r = Run()
        r.data = {c: np.array([0.1025, -0.05]) for c in ("m_em", "m_em_ref", "u_b", "delta2")}
        r.data["t"] = np.array([0.0, 1.0])
        r.data["r_p1"] = np.array([0.0198, -0.025])
        r.data["r_p1_dot"] = np.array([0.00254, 0.0])
        mod.to_pilot_units(r)
        self.assertAlmostEqual(r.data["m_em"][0], -100.0)  # 102.5 g heavy at 1025: -100 cm^3
        self.assertAlmostEqual(r.data["u_b"][1], 0.05 / 1025 * 1e6)
        self.assertAlmostEqual(r.data["r_p1"][0], 19.8)
        self.assertAlmostEqual(r.data["r_p1_dot"][0], 2.54)
        r.data = {c: np.array([0.1025]) for c in ("m_em", "m_em_ref", "u_b", "delta2")}
        r.data.update(t=np.array([0.0]), r_p1=np.array([0.0]), r_p1_dot=np.array([0.0]),
                      rho=np.array([1025.0 * 1.025]))
        mod.to_pilot_units(r)
        self.assertAlmostEqual(r.data["m_em"][0], -100.0 / 1.025)

    def test_out_scenario_and_format(self):
        os.makedirs(os.path.join(self.tmp, "sim"))
        d = make_dir(os.path.join(self.tmp, "sim"), "nominal")
        write_csv(os.path.join(d, "disturbance_cascade_vgstw.csv"), HEADER, synthetic_rows(50))
        with open(os.path.join(d, "metrics.csv"), "a", newline="") as f:
            csv.writer(f).writerow(metrics_row("disturbance_cascade", "vgstw", "ok", 4.9))
        figs = os.path.join(self.tmp, "figs")
        rc, out, err = run_tool(d, "--out", figs, "--scenario", "disturbance_cascade")
        self.assertEqual(rc, 0, err)
        self.assertEqual(sorted(os.listdir(figs)),
                         sorted(f"disturbance_cascade_{t}.png" for t in TOPICS))
        for name in os.listdir(figs):
            self.assertValidPng(os.path.join(figs, name))
        rc, out, err = run_tool(d, "--out", figs, "--scenario", "nominal", "--format", "svg")
        self.assertEqual(rc, 0, err)
        self.assertTrue(os.path.isfile(os.path.join(figs, "nominal_sliding.svg")))
        rc, out, err = run_tool(d, "--scenario", "no_such_scenario")
        self.assertCleanError(rc, err, 2, "no_such_scenario", "nominal")

    def test_envelope_and_structure_inference(self):
        mod = load_tool_module()
        d = make_dir(self.tmp, "parameter_variation")
        runs = mod.find_runs(d)
        self.assertEqual([(r.scenario, r.controller) for r in runs],
                         [("parameter_variation", "stw"), ("parameter_variation", "vgstw")])
        metrics = mod.read_metrics(os.path.join(d, "metrics.csv"))
        mod.attach_metrics(runs, metrics, "metrics.csv")
        for r in runs:
            r.data = mod.read_trace(r.path)
            mod.infer_exit(r)
        stw, vgstw = runs
        self.assertAlmostEqual(stw.exit_time, 12.3)
        self.assertIn("v1 <= 0", stw.exit_reason)
        self.assertIsNone(vgstw.exit_time)
        # first_exit_time (when present and finite) wins over t_end; 'structure' column is used.
        r = mod.Run("x/nominal_cascade_stw.csv", "nominal_cascade", "stw")
        r.metrics = {"scenario": "nominal", "structure": "cascade", "status": "ok",
                     "t_end": 60.0, "first_exit_time": 2.5}
        mod.attach_metrics([r], [dict(r.metrics, controller="stw", _line=2)], "metrics.csv")
        self.assertEqual(r.metrics["scenario"], "nominal")
        mod.infer_exit(r)
        self.assertEqual(r.exit_time, 2.5)
        self.assertEqual(mod.infer_structure(r), "cascade")
        r2 = mod.Run("x/nominal_single_loop_vgstw.csv", "nominal_single_loop", "vgstw")
        self.assertEqual(mod.infer_structure(r2), "single-loop")

    def test_diverging_run_does_not_flatten_the_axis(self):
        mod = load_tool_module()
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
        y = np.sin(np.linspace(0, 20, 500)) * 20.0  # a +-20 deg transient ...
        y[-3:] = [1e10, 1e60, 1e132]                # ... that blows up in its last samples
        fig, ax = plt.subplots()
        ax.plot(np.arange(y.size), y)
        mod.robust_ylim(ax, [y])
        lo, hi = ax.get_ylim()
        self.assertLess(hi, 100.0)
        self.assertGreater(hi, 15.0)
        self.assertLess(lo, -15.0)
        # a well-behaved series keeps matplotlib's own limits
        fig2, ax2 = plt.subplots()
        ax2.plot(y[:-3])
        before = ax2.get_ylim()
        mod.robust_ylim(ax2, [y[:-3]])
        self.assertEqual(ax2.get_ylim(), before)
        plt.close(fig)
        plt.close(fig2)

    def test_third_controller_and_extra_column(self):
        """A controller other than stw/vgstw (gstw) is found through metrics.csv and plotted with
        its own name and colour; its trace has its columns in another order plus an extra text
        column, and lacks columns the figures do not use."""
        d = make_dir(self.tmp, "nominal")
        keep = [c for c in HEADER if c not in ("omega2", "z2")]  # not plotted: not required
        header = ["note"] + list(reversed(keep))
        rows = [["gstw run"] + [r[HEADER.index(c)] for c in reversed(keep)]
                for r in synthetic_rows(150, chatter=1e-4)]
        write_csv(os.path.join(d, "nominal_gstw.csv"), header, rows)
        with open(os.path.join(d, "metrics.csv"), "a", newline="") as f:
            csv.writer(f).writerow(metrics_row("nominal", "gstw", "ok", 14.9))
        rc, out, err = run_tool(d)
        self.assertEqual(rc, 0, err)
        self.assertNotIn("warning", err)
        for t in TOPICS:
            self.assertValidPng(os.path.join(d, "figures", f"nominal_{t}.png"))

        mod = load_tool_module()
        runs = mod.runs_from_metrics(d, mod.read_metrics(os.path.join(d, "metrics.csv")),
                                     "metrics.csv")
        self.assertEqual([(r.scenario, r.controller) for r in runs],
                         [("nominal", "stw"), ("nominal", "vgstw"), ("nominal", "gstw")])
        for r in runs:
            r.data = mod.read_trace(r.path)
            mod.infer_exit(r)
        gstw = runs[2]
        self.assertEqual(len(gstw.data["t"]), 150)
        self.assertEqual(gstw.data["theta"][5], float(rows[5][header.index("theta")]))
        self.assertNotIn("note", gstw.data)
        order = mod.assign_styles(runs)
        self.assertEqual(order, {"stw": 0, "vgstw": 1, "gstw": 2})
        self.assertEqual([r.name for r in runs], ["STW", "VGSTW", "gstw"])
        self.assertEqual([r.label for r in runs], ["STW (rk4)", "VGSTW (rk4)", "gstw (rk4)"])
        self.assertEqual(len({r.color for r in runs}), 3)
        self.assertEqual(runs[0].color, "tab:blue")
        self.assertEqual(runs[1].color, "tab:orange")

        # Every controller is in the legend of every figure.
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        seen = []  # the legend labels of each figure saved
        collect = mod.collect_legend

        def recording(axes):
            handles, labels = collect(axes)
            seen.append(labels)
            return handles, labels

        mod.collect_legend = recording
        try:
            figs = mod.FigureSet(plt, "nominal", runs, os.path.join(self.tmp, "figs"), "png", 50,
                                 0.25, 0.1)
            os.makedirs(os.path.join(self.tmp, "figs"))
            for t in TOPICS:
                getattr(figs, t)()
        finally:
            mod.collect_legend = collect
        self.assertEqual(len(seen), len(TOPICS))
        for labels in seen:
            for lab in ("STW (rk4)", "VGSTW (rk4)", "gstw (rk4)"):
                self.assertIn(lab, labels)

        # A column the plots need, missing from the third trace: named in the error.
        i = header.index("xi")
        write_csv(os.path.join(d, "nominal_gstw.csv"), header[:i] + header[i + 1:],
                  [r[:i] + r[i + 1:] for r in rows])
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_gstw.csv", "missing column", "xi")

    def test_traces_come_from_metrics(self):
        d = make_dir(self.tmp, "nominal")
        # A trace metrics.csv does not name is reported, not silently plotted or dropped.
        write_csv(os.path.join(d, "other_pid.csv"), HEADER, synthetic_rows(20))
        rc, out, err = run_tool(d)
        self.assertEqual(rc, 0, err)
        self.assertIn("other_pid.csv: not named by", err)
        self.assertFalse(any("other" in l for l in out.splitlines()))
        # A run metrics.csv lists whose trace is missing is an error naming the file.
        with open(os.path.join(d, "metrics.csv"), "a", newline="") as f:
            csv.writer(f).writerow(metrics_row("nominal", "gstw", "ok", 14.9))
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "metrics.csv", "line 4", "gstw", "nominal_gstw.csv")
        # Without metrics.csv every <scenario>_<controller>.csv is a run (controller after the
        # last '_'), whatever the controller's name.
        os.remove(os.path.join(d, "metrics.csv"))
        rc, out, err = run_tool(d, "--no-metrics")
        self.assertEqual(rc, 0, err)
        for sc in ("nominal", "other"):
            self.assertValidPng(os.path.join(d, "figures", f"{sc}_sliding.png"))

    def test_help(self):
        rc, out, err = run_tool("--help")
        self.assertEqual(rc, 0, err)
        for word in ("DIR", "--out", "FIGDIR", "--scenario", "--format", "metrics.csv"):
            self.assertIn(word, out)

    # --- errors ---------------------------------------------------------------------------------
    def test_missing_column(self):
        d = make_dir(self.tmp)
        path = os.path.join(d, "nominal_stw.csv")
        rows = synthetic_rows(20)
        i = HEADER.index("theta_ref")
        write_csv(path, HEADER[:i] + HEADER[i + 1:], [r[:i] + r[i + 1:] for r in rows])
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_stw.csv", "theta_ref")

    def test_missing_metrics_column(self):
        d = make_dir(self.tmp)
        path = os.path.join(d, "metrics.csv")
        with open(path) as f:
            rows = list(csv.reader(f))
        i = rows[0].index("status")
        write_csv(path, rows[0][:i] + rows[0][i + 1:], [r[:i] + r[i + 1:] for r in rows[1:]])
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "metrics.csv", "status")

    def test_non_numeric_value(self):
        d = make_dir(self.tmp)
        rows = synthetic_rows(20)
        rows[5][HEADER.index("s2")] = "garbage"
        write_csv(os.path.join(d, "nominal_vgstw.csv"), HEADER, rows)
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_vgstw.csv", "line 7", "s2", "garbage")

    def test_no_header_and_short_row(self):
        d = make_dir(self.tmp)
        rows = synthetic_rows(20)
        path = os.path.join(d, "nominal_stw.csv")
        with open(path, "w", newline="") as f:
            csv.writer(f).writerows(rows)
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_stw.csv", "header")
        rows[3] = rows[3][:-2]
        write_csv(path, HEADER, rows)
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_stw.csv", "line 5")
        write_csv(path, HEADER, [])
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "nominal_stw.csv", "no data rows")

    def test_missing_dir_and_no_traces(self):
        rc, out, err = run_tool(os.path.join(self.tmp, "does_not_exist"))
        self.assertCleanError(rc, err, 2, "does_not_exist", "no such directory")
        rc, out, err = run_tool()
        self.assertCleanError(rc, err, 2, "DIR")
        rc, out, err = run_tool(self.tmp)
        self.assertCleanError(rc, err, 1, "no traces")

    def test_missing_metrics_file(self):
        d = make_dir(self.tmp)
        os.remove(os.path.join(d, "metrics.csv"))
        rc, out, err = run_tool(d)
        self.assertCleanError(rc, err, 1, "metrics.csv", "--no-metrics")
        rc, out, err = run_tool(d, "--no-metrics")
        self.assertEqual(rc, 0, err)
        self.assertValidPng(os.path.join(d, "figures", "nominal_sliding.png"))

    def test_matplotlib_missing(self):
        d = make_dir(self.tmp)
        fake = os.path.join(self.tmp, "fake_site")
        os.makedirs(os.path.join(fake, "matplotlib"))
        with open(os.path.join(fake, "matplotlib", "__init__.py"), "w") as f:
            f.write("raise ImportError('No module named matplotlib (simulated)')\n")
        env = dict(os.environ, PYTHONPATH=fake)
        rc, out, err = run_tool(d, env=env)
        self.assertCleanError(rc, err, 3, "install python3-matplotlib",
                              "scripts/install-deps.sh --plots")


if __name__ == "__main__":
    unittest.main(verbosity=2)

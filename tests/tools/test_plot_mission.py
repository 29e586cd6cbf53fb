#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Tests for tools/plot_mission.py: the three mission figures from a synthetic aug_sim folder, and
the refusals (no yos.csv, a trace without the mission columns, an unknown scenario).

Run directly (/usr/bin/python3 tests/tools/test_plot_mission.py) or through CTest (tools_plot_mission).
"""
import csv
import math
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.normpath(os.path.join(HERE, "..", "..", "tools", "plot_mission.py"))
PYTHON = sys.executable or "/usr/bin/python3"
COLUMNS = ("t", "x", "z", "theta", "theta_ref", "m_em", "m_em_ref", "xi", "xi_target", "leg", "yo",
           "z_target")
YO_COLUMNS = ("scenario", "controller", "integrator", "yo", "complete", "E_pump", "E_drive",
              "E_hotel")
FIGURES = ("mission_path", "energy_per_yo", "mission_traces")


def write_folder(d, columns=COLUMNS):
    """Two yos of a saw between 5 and 50 m for stw and vgstw, and their yos.csv."""
    with open(os.path.join(d, "yos.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(YO_COLUMNS)
        for c in ("stw", "vgstw"):
            for yo in (1, 2):
                w.writerow(["saw", c, "rk4", yo, 1, 500 + yo, 20, 370])
    for c in ("stw", "vgstw"):
        with open(os.path.join(d, f"saw_{c}.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(columns)
            for k in range(400):
                t = 5.0 * k
                phase = (t % 700) / 700
                leg = 0 if phase < 0.5 else 1
                z = 5 + 90 * phase if leg == 0 else 95 - 90 * phase
                xi = (-25 if leg == 0 else 25) * math.pi / 180
                row = {"t": t, "x": 0.27 * t, "z": z, "theta": xi + 0.03, "theta_ref": xi + 0.03,
                       "m_em": 0.047 if leg == 0 else -0.047, "m_em_ref": 0.047 if leg == 0 else -0.047,
                       "xi": xi, "xi_target": xi, "leg": leg, "yo": 1 + int(t // 700),
                       "z_target": 50 if leg == 0 else 5}
                w.writerow([row[col] for col in columns])


def run(*args):
    return subprocess.run([PYTHON, TOOL, *args], capture_output=True, text=True, timeout=120)


class PlotMission(unittest.TestCase):
    def test_writes_the_three_figures(self):
        with tempfile.TemporaryDirectory() as d:
            write_folder(d)
            r = run(d, "--out", os.path.join(d, "figs"))
            self.assertEqual(r.returncode, 0, r.stderr)
            for fig in FIGURES:
                p = os.path.join(d, "figs", f"saw_{fig}.png")
                self.assertTrue(os.path.exists(p), p)
                with open(p, "rb") as f:
                    self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_refusals(self):
        with tempfile.TemporaryDirectory() as d:
            r = run(d)
            self.assertEqual(r.returncode, 1)
            self.assertIn("yos.csv", r.stderr)
            write_folder(d, columns=COLUMNS[:-1])  # no z_target column
            r = run(d)
            self.assertEqual(r.returncode, 1)
            self.assertIn("z_target", r.stderr)
            write_folder(d)
            r = run(d, "--scenario", "nope")
            self.assertEqual(r.returncode, 2)
            self.assertIn("nope", r.stderr)


if __name__ == "__main__":
    unittest.main()

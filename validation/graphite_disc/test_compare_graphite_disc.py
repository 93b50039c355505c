#!/usr/bin/python3
"""Self-test of compare_graphite_disc.py on synthetic snapshots: a radial-velocity pulse that
moves at c_L passes, one at the bulk speed fails (exit 1), a snapshot without the stress
columns is bad input (exit 2); the quasi-static hoop stress matches a direct quadrature."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)
from common.snapshot import write_csv  # noqa: E402
import compare_graphite_disc as cg  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_graphite_disc.py")
C_L = math.sqrt((6.4e9 + 4 * 4.8e9 / 3) / 1830)


def snapshot(path, r_peak, stress=True):
    g = np.arange(-0.03, 0.03, 5e-4) + 2.5e-4
    x, y = np.meshgrid(g, g)
    x, y = x.ravel(), y.ravel()
    r = np.hypot(x, y)
    keep = r < 0.03
    x, y, r = x[keep], y[keep], r[keep]
    vr = np.exp(-((r - r_peak) ** 2) / (2 * 0.003 ** 2))
    cols = {"x": x, "y": y, "vx": vr * x / r, "vy": vr * y / r, "p": np.zeros_like(r)}
    if stress:
        cols.update({"S_xx": np.zeros_like(r), "S_yy": np.zeros_like(r),
                     "S_xy": np.zeros_like(r)})
    write_csv(path, cols)


class CompareGraphiteDisc(unittest.TestCase):
    def run_script(self, r2, stress=True):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            snapshot(a, 0.010)
            snapshot(b, r2, stress)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--t", "0", "--t2", "3.5e-6"],
                                  capture_output=True, text=True).returncode

    def test_longitudinal_speed_passes(self):
        self.assertEqual(self.run_script(0.010 + C_L * 3.5e-6), 0)

    def test_bulk_speed_fails(self):
        self.assertEqual(self.run_script(0.010 + math.sqrt(6.4e9 / 1830) * 3.5e-6), 1)

    def test_missing_stress_is_bad_input(self):
        self.assertEqual(self.run_script(0.019, stress=False), 2)

    def test_static_hoop_against_quadrature(self):
        b, t0, s, alpha, e_mod, nu = 0.03, 100.0, 3e-3, 4e-6, 11.5e9, 0.2
        rr = np.linspace(0, b, 200001)
        t = t0 * np.exp(-rr ** 2 / (2 * s * s))
        f = t * rr
        cum = np.concatenate([[0], np.cumsum(0.5 * (f[1:] + f[:-1]) * np.diff(rr))])
        for k in (20000, 100000, 200000):
            r = rr[k]
            want = alpha * e_mod / (1 - nu) * (cum[-1] / b ** 2 + cum[k] / r ** 2 - t[k])
            got = float(cg.static_hoop(np.array([r]), b, t0, s, alpha, e_mod, nu)[0])
            self.assertAlmostEqual(got / want, 1.0, places=6)


if __name__ == "__main__":
    unittest.main()

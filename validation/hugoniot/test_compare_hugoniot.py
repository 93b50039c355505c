#!/usr/bin/python3
"""Self-test of compare_hugoniot.py without the solver: snapshots made from the exact
Rankine-Hugoniot step (mercury, u_p = 300 m/s) pass; a shock on the wrong Hugoniot slope
(s 1.79 instead of 2.047: U_s 2.7 % low, rho1 and p1 off with it), a plateau 5 % under
p1, or a shock that has not moved, fail; unreadable input is exit 2."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common.snapshot import write_csv  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_hugoniot.py")
RHO0, C0, S, UP = 13540.0, 1490.0, 2.047, 300.0
ARGS = ["--rho0", str(RHO0), "--c0", str(C0), "--s", str(S), "--up", str(UP)]


def fake(path, t, s=S, p_scale=1.0, frozen=False):
    us = C0 + s * UP
    rho1, p1 = RHO0 * us / (us - UP), RHO0 * us * UP * p_scale
    x = np.linspace(-0.01, 0.01, 2001)
    xs = (us - UP) * (1.5e-6 if frozen else t)
    w = 2e-5                                          # a smeared front, as SPH's
    inside = 0.5 * (1 - np.tanh((np.abs(x) - xs) / w))
    write_csv(path, {"x": x, "vx": -np.sign(x) * UP * (1 - inside),
                     "rho": RHO0 + (rho1 - RHO0) * inside, "p": p1 * inside,
                     "e": 0.5 * UP ** 2 * inside})


class CompareHugoniot(unittest.TestCase):
    def run_case(self, plot=False, **kw):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            fake(a, 1.5e-6, **kw)
            fake(b, 3e-6, **kw)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--t", "1.5e-6", "3e-6"] + ARGS +
                                  ["--json", os.path.join(d, "m.json")] +
                                  (["--plot", os.path.join(d, "p.png")] if plot else []),
                                  capture_output=True, text=True).returncode

    def test_exact_jump_passes(self):
        self.assertEqual(self.run_case(plot=True), 0)

    def test_wrong_hugoniot_slope_fails(self):
        self.assertEqual(self.run_case(s=1.79), 1)

    def test_low_plateau_pressure_fails(self):
        self.assertEqual(self.run_case(p_scale=0.95), 1)

    def test_shock_that_does_not_move_fails(self):
        self.assertEqual(self.run_case(frozen=True), 1)

    def test_unreadable_input_is_2(self):
        r = subprocess.run([sys.executable, SCRIPT, "/nonexistent.csv", "/nonexistent2.csv",
                            "--t", "1", "2"] + ARGS, capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""Self-test of compare_free_fall.py without the solver: the exact leap-frog fall passes;
a fall that lags one step, velocities at the whole step (v = g t instead of the stored
g (t - dt/2)) and one particle nudged by 1e-6 of the fall fail; unreadable input is 2."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common.snapshot import write_csv  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_free_fall.py")
T, DT, G = 0.2, 2.5e-4, 9.81


def write(path, t, t_v, nudge=0.0):
    gx, gy = np.meshgrid(np.arange(20) * 0.005 + 0.0025, np.arange(20) * 0.005 + 0.0025)
    x, y = gx.ravel(), gy.ravel() - 0.5 * G * t ** 2
    y[7] += nudge
    order = np.random.default_rng(1).permutation(len(x))   # the file order is not the lattice order
    write_csv(path, {"x": x[order], "y": y[order], "vx": np.zeros(len(x)),
                     "vy": np.full(len(x), -G * t_v), "rho": np.ones(len(x))}, exact=True)


class CompareFreeFall(unittest.TestCase):
    def run_case(self, t=T, t_v=T - 0.5 * DT, nudge=0.0):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            write(a, 0.0, 0.0)
            write(b, t, t_v, nudge)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--t", str(T), "--dt", str(DT),
                                   "--json", os.path.join(d, "m.json")],
                                  capture_output=True, text=True).returncode

    def test_exact_fall_passes(self):
        self.assertEqual(self.run_case(), 0)

    def test_fall_one_step_late_fails(self):
        self.assertEqual(self.run_case(t=T - DT, t_v=T - 1.5 * DT), 1)

    def test_whole_step_velocity_fails(self):
        self.assertEqual(self.run_case(t_v=T), 1)

    def test_one_nudged_particle_fails(self):
        self.assertEqual(self.run_case(nudge=1e-6 * 0.5 * G * T ** 2), 1)

    def test_unreadable_input_is_2(self):
        r = subprocess.run([sys.executable, SCRIPT, "/nonexistent.csv", "/nonexistent2.csv",
                            "--t", "1", "--dt", "1e-3"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

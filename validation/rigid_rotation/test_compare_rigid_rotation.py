#!/usr/bin/python3
"""Self-test of compare_rigid_rotation.py without the solver: an exactly coasting disc
passes; a disc whose rim has slowed by 1e-6 (a spurious torque) or whose particles turned
with the disc instead of coasting (a centripetal force that is not there) fails; an initial
snapshot that is no rigid rotation, or unreadable input, is 2."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common.snapshot import write_csv  # noqa: E402
SCRIPT = os.path.join(HERE, "compare_rigid_rotation.py")
W, T = 10.0, 0.1


def disc():
    k = np.arange(-20, 20) + 0.5
    gx, gy = np.meshgrid(k * 0.005, k * 0.005)
    x, y = gx.ravel(), gy.ravel()
    keep = np.hypot(x, y) < 0.1
    return x[keep], y[keep]


def write(path, t, slow_rim=0.0, turned=False, omega0=W):
    x0, y0 = disc()
    vx, vy = -omega0 * y0, omega0 * x0
    r = np.hypot(x0, y0)
    f = 1.0 - slow_rim * (r > 0.09)
    vx, vy = vx * f, vy * f
    if turned:                                   # rigidly rotated by omega t
        c, s = np.cos(W * t), np.sin(W * t)
        x, y = c * x0 - s * y0, s * x0 + c * y0
        vx, vy = -W * y, W * x
    else:
        x, y = x0 + vx * t, y0 + vy * t
    write_csv(path, {"x": x, "y": y, "vx": vx, "vy": vy, "m": np.full(len(x), 2.5e-5)}, exact=True)


class CompareRigidRotation(unittest.TestCase):
    def run_case(self, omega0=W, **kw):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            write(a, 0.0, omega0=omega0)
            write(b, T, **kw)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--t", str(T), "--omega", str(W),
                                   "--json", os.path.join(d, "m.json")],
                                  capture_output=True, text=True).returncode

    def test_coasting_disc_passes(self):
        self.assertEqual(self.run_case(), 0)

    def test_slowed_rim_fails(self):
        self.assertEqual(self.run_case(slow_rim=1e-6), 1)

    def test_turning_disc_fails(self):
        self.assertEqual(self.run_case(turned=True), 1)

    def test_not_a_rigid_rotation_is_2(self):
        self.assertEqual(self.run_case(omega0=9.0), 2)

    def test_unreadable_input_is_2(self):
        r = subprocess.run([sys.executable, SCRIPT, "/nonexistent.csv", "/nonexistent2.csv",
                            "--t", "1", "--omega", "1"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

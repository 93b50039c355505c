#!/usr/bin/python3
"""Self-test of compare_lattice_rest.py without the solver: an unchanged lattice (file
order shuffled, positions within round-off) passes; one particle moving at 1e-8 c0, a
density change of 1e-8 or an energy change of 1e-8 fails; unreadable input is 2."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common.snapshot import write_csv  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_lattice_rest.py")
DX, C0 = 0.005, 0.748


def write(path, seed, v=0.0, drho=0.0, de=0.0):
    gx, gy = np.meshgrid(np.arange(20) * DX + 0.5 * DX, np.arange(20) * DX + 0.5 * DX)
    x, y = gx.ravel(), gy.ravel()
    n = len(x)
    rng = np.random.default_rng(seed)
    x = x + rng.uniform(-1e-17, 1e-17, n)               # round-off, across the cell-centre ties
    vx, rho, e = np.zeros(n), np.ones(n), np.ones(n)
    vx[11] += v
    rho[23] += drho
    e[31] += de
    o = rng.permutation(n)
    write_csv(path, {"x": x[o], "y": y[o], "vx": vx[o], "vy": np.zeros(n), "rho": rho[o], "e": e[o]}, exact=True)


class CompareLatticeRest(unittest.TestCase):
    def run_case(self, **kw):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            write(a, 1)
            write(b, 2, **kw)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--dx", str(DX), "--c0", str(C0),
                                   "--json", os.path.join(d, "m.json")],
                                  capture_output=True, text=True).returncode

    def test_unchanged_lattice_passes(self):
        self.assertEqual(self.run_case(), 0)

    def test_moving_particle_fails(self):
        self.assertEqual(self.run_case(v=1e-8 * C0), 1)

    def test_density_change_fails(self):
        self.assertEqual(self.run_case(drho=1e-8), 1)

    def test_energy_change_fails(self):
        self.assertEqual(self.run_case(de=1e-8), 1)

    def test_unreadable_input_is_2(self):
        r = subprocess.run([sys.executable, SCRIPT, "/nonexistent.csv", "/nonexistent2.csv",
                            "--dx", "1", "--c0", "1"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

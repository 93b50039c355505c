#!/usr/bin/python3
"""Self-test of compare_hydrostatic.py without the solver: a column ringing about the
hydrostatic state (p = rho0 g (H - y) (1 + A sin) over whole periods) passes; the same
column 5 % too heavy, or ringing about a state with the floor pressure 5 % high, fails;
a folder with no snapshot is exit 2."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common.snapshot import write_csv  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_hydrostatic.py")
RHO0, G, DX, H = 1000.0, 9.81, 0.01, 0.2


def column(d, scale=1.0, floor_bias=0.0, snapshots=40):
    gx, gy = np.meshgrid(np.arange(10) * DX + 0.5 * DX, np.arange(20) * DX + 0.5 * DX)
    x, y = gx.ravel(), gy.ravel()
    depth = H - y
    for k in range(snapshots):                     # two whole periods of a +-30 % ringing
        ring = 0.3 * np.sin(2 * np.pi * k / 20) * depth / H
        p = RHO0 * G * depth * scale * (1 + ring) + floor_bias * RHO0 * G * H * (1 - y / H) ** 4
        write_csv(os.path.join(d, "tank_%06d.csv" % k), {"x": x, "y": y, "p": p})


class CompareHydrostatic(unittest.TestCase):
    def run_case(self, **kw):
        with tempfile.TemporaryDirectory() as d:
            column(d, **kw)
            return subprocess.run([sys.executable, SCRIPT, d, "--dx", str(DX), "--json",
                                   os.path.join(d, "m.json")], capture_output=True, text=True).returncode

    def test_hydrostatic_column_passes(self):
        self.assertEqual(self.run_case(), 0)

    def test_heavy_column_fails(self):
        self.assertEqual(self.run_case(scale=1.05), 1)

    def test_floor_pressure_bias_fails(self):
        self.assertEqual(self.run_case(floor_bias=0.05), 1)

    def test_no_snapshot_is_2(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([sys.executable, SCRIPT, d, "--dx", str(DX)], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/python3
"""Self-test of compare_plate.py on synthetic runs: a plate ringing at the thin-plate period
for 5 periods passes; one 10 % slow, one stopped after 3 periods, one whose energy decays to
a sixth and one that blows up fail (exit 1); a statistics file without `kinetic` is bad input
(exit 2); the theory period is the closed form's."""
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
import compare_plate as cp  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_plate.py")
T = cp.theory_period(3.25e6, 7.15e5, 1000.0, 0.2, 0.02)


def run(period, periods=5.1, decay=0.0, kinetic=True):
    with tempfile.TemporaryDirectory() as d:
        t = np.arange(0.0, periods * T, 2e-4)
        w = 2 * math.pi / period
        amp = np.exp(-decay * t / T)
        probe = os.path.join(d, "probe.csv")
        stats = os.path.join(d, "statistics.csv")
        write_csv(probe, {"time": t, "vy": 0.06 * amp * np.cos(w * t)})
        cols = {"time": t}
        cols["kinetic" if kinetic else "internal"] = 0.16 * amp ** 2 * np.cos(w * t) ** 2
        write_csv(stats, cols)
        return subprocess.run([sys.executable, SCRIPT, probe, stats], capture_output=True,
                              text=True).returncode


class ComparePlate(unittest.TestCase):
    def test_theory_period_passes(self):
        self.assertEqual(run(T), 0)

    def test_slow_plate_fails(self):
        self.assertEqual(run(1.1 * T), 1)

    def test_short_run_fails(self):
        self.assertEqual(run(T, periods=3.1), 1)

    def test_decaying_energy_fails(self):
        self.assertEqual(run(T, decay=0.2), 1)  # last peak exp(-0.4 * 4.5) = 0.17 of the first

    def test_growing_energy_fails(self):
        self.assertEqual(run(T, decay=-0.05), 1)

    def test_missing_kinetic_is_bad_input(self):
        self.assertEqual(run(T, kinetic=False), 2)

    def test_theory_period(self):
        e_mod = 9 * 3.25e6 * 7.15e5 / (3 * 3.25e6 + 7.15e5)
        nu = (3 * 3.25e6 - 2 * 7.15e5) / (2 * (3 * 3.25e6 + 7.15e5))
        self.assertAlmostEqual(e_mod, 1.99845e6, delta=10)
        self.assertAlmostEqual(nu, 0.397516, places=5)
        self.assertAlmostEqual(T, 0.25413, places=4)


if __name__ == "__main__":
    unittest.main()

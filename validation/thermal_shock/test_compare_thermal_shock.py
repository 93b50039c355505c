#!/usr/bin/python3
"""Self-test of compare_thermal_shock.py without the solver: snapshots made from the exact
simple waves (each p value of the half pulse travelling at c(p) + u(p) on the isentrope)
pass; a pulse 10 % too weak, or one moving at c0 (linear acoustics), fails."""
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
from compare_thermal_shock import ShockEos  # noqa: E402

SCRIPT = os.path.join(HERE, "compare_thermal_shock.py")
EOS = ShockEos(13540.0, 1490.0, 1.96, 2.047)
ISE = EOS.isentrope()
AMP = 0.5 * 1.96 * 13540.0 * 27800.0


def fake(path, t, scale=1.0, linear=False):
    xi = np.linspace(1e-6, 0.01, 4000)
    p = scale * AMP * np.exp(-0.5 * (xi / 1e-3) ** 2)
    u, c, rho = (np.interp(p, ISE["p"], ISE[k]) for k in ("u", "c", "rho"))
    x = xi + (1490.0 if linear else c + u) * t
    write_csv(path, {"x": np.concatenate([-x[::-1], x]), "vx": np.concatenate([-u[::-1], u]),
                     "rho": np.concatenate([rho[::-1], rho]), "p": np.concatenate([p[::-1], p]),
                     "c": np.concatenate([c[::-1], c])})


class CompareThermalShock(unittest.TestCase):
    def run_case(self, **kw):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.csv"), os.path.join(d, "b.csv")
            fake(a, 5e-6, **kw)
            fake(b, 1e-5, **kw)
            return subprocess.run([sys.executable, SCRIPT, a, b, "--t", "5e-6", "1e-5",
                                   "--json", os.path.join(d, "m.json")],
                                  capture_output=True, text=True).returncode

    def test_exact_simple_waves_pass(self):
        self.assertEqual(self.run_case(), 0)

    def test_weak_pulse_fails(self):
        self.assertEqual(self.run_case(scale=0.9), 1)

    def test_pulse_at_c0_fails_the_speed(self):
        self.assertEqual(self.run_case(linear=True), 1)

    def test_unreadable_input_is_2(self):
        r = subprocess.run([sys.executable, SCRIPT, "/nonexistent.csv", "--t", "1e-5"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


if __name__ == "__main__":
    unittest.main()

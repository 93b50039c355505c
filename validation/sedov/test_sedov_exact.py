#!/usr/bin/python3
"""Tests of the Sedov-Taylor solution: published constants, energy integral of the
dimensional profiles, strong-shock jump, central limits.  Run directly with python3."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sedov_exact import SIGMA, SedovSolution  # noqa: E402


def simpson(y, x):
    n = len(x) - 1
    assert n % 2 == 0
    dx = (x[-1] - x[0]) / n
    return dx / 3.0 * (y[0] + y[-1] + 4.0 * y[1:-1:2].sum() + 2.0 * y[2:-1:2].sum())


class Constants(unittest.TestCase):
    # Kamm & Timmes (2007), E = alpha rho0 R^(nu+2) / t^2 (planar: half-space energy),
    # so xi0 = alpha^(-1/(nu+2)); Taylor's 1.033 for air; 1.1517 for gamma = 5/3.
    def test_spherical_gamma_1_4(self):
        s = SedovSolution(3, 1.4)
        print("\nspherical gamma 1.4: xi0 = %.5f (alpha = %.5f)" % (s.xi0, s.xi0 ** -5))
        self.assertAlmostEqual(s.xi0 ** -5, 0.8510, delta=2e-4)
        self.assertAlmostEqual(s.xi0, 1.0328, delta=2e-4)

    def test_spherical_gamma_5_3(self):
        s = SedovSolution(3, 5.0 / 3.0)
        print("\nspherical gamma 5/3: xi0 = %.5f" % s.xi0)
        self.assertAlmostEqual(s.xi0, 1.1517, delta=2e-4)

    def test_cylindrical_gamma_1_4(self):
        s = SedovSolution(2, 1.4)
        print("\ncylindrical gamma 1.4: xi0 = %.5f (alpha = %.5f)" % (s.xi0, s.xi0 ** -4))
        self.assertAlmostEqual(s.xi0 ** -4, 0.9840, delta=2e-4)
        self.assertAlmostEqual(s.xi0, 1.004, delta=5e-4)

    def test_planar_gamma_1_4(self):
        s = SedovSolution(1, 1.4)
        # our E is the total on both sides of the plane: alpha_KT = xi0^-3 / 2
        self.assertAlmostEqual(s.xi0 ** -3 / 2.0, 0.5385, delta=3e-4)

    def test_converged_in_steps(self):
        a = SedovSolution(3, 1.4, steps=4000).xi0
        b = SedovSolution(3, 1.4, steps=16000, lambda_min=3e-3).xi0
        self.assertLess(abs(a - b), 1e-7)


class Profiles(unittest.TestCase):
    def energy(self, nu, gamma, E=2.5, rho0=1.3, t=0.7):
        s = SedovSolution(nu, gamma)
        R = s.shock_radius(t, E, rho0)
        r = np.linspace(0.0, R * (1.0 - 1e-12), 40001)
        rho, u, p, e = s.profiles(r, t, E, rho0)
        dens = 0.5 * rho * u * u + p / (gamma - 1.0)
        return simpson(SIGMA[nu] * r ** (nu - 1) * dens, r)

    def test_energy_integral(self):
        for nu in (2, 3):
            for gamma in (1.4, 5.0 / 3.0, 1.2):
                En = self.energy(nu, gamma)
                self.assertLess(abs(En / 2.5 - 1.0), 1e-3, "nu=%d gamma=%g: E=%.6g" % (nu, gamma, En))

    def test_post_shock_rankine_hugoniot(self):
        E, rho0, t = 1.0e5, 1.2, 2e-3  # SI-like: J (spherical), kg/m^3, s
        for nu in (2, 3):
            for gamma in (1.4, 5.0 / 3.0):
                s = SedovSolution(nu, gamma)
                R = s.shock_radius(t, E, rho0)
                D = s.shock_speed(t, E, rho0)
                rho, u, p, e = s.profiles(np.array([R * (1 - 1e-9), R * (1 + 1e-9)]), t, E, rho0)
                # independent strong-shock jump from the Rankine-Hugoniot relations:
                # mass rho0 D = rho2 (D - u2); momentum rho0 D^2 = rho2 (D-u2)^2 + p2;
                # energy D^2/2 = (D-u2)^2/2 + gamma/(gamma-1) p2/rho2
                rho2, u2, p2 = rho[0], u[0], p[0]
                self.assertAlmostEqual(rho0 * D / (rho2 * (D - u2)), 1.0, places=6)
                self.assertAlmostEqual((rho2 * (D - u2) ** 2 + p2) / (rho0 * D * D), 1.0, places=6)
                self.assertAlmostEqual(((D - u2) ** 2 / 2 + gamma / (gamma - 1) * p2 / rho2) / (D * D / 2),
                                       1.0, places=6)
                self.assertAlmostEqual(rho2 / rho0, (gamma + 1) / (gamma - 1), places=6)
                # ambient outside
                self.assertEqual(rho[1], rho0)
                self.assertEqual(u[1], 0.0)
                self.assertEqual(p[1], 0.0)

    def test_central_limits(self):
        # near the centre u -> alpha r / (gamma t) and rho ~ r^(nu/(gamma-1))
        for nu in (2, 3):
            gamma = 1.4
            s = SedovSolution(nu, gamma)
            t = 1.0
            R = s.shock_radius(t, 1.0, 1.0)
            r = np.array([0.02, 0.04]) * R
            rho, u, p, e = s.profiles(r, t, 1.0, 1.0)
            np.testing.assert_allclose(u, 2.0 / (nu + 2) * r / (gamma * t), rtol=1e-4)
            slope = math.log(rho[1] / rho[0]) / math.log(2.0)
            self.assertAlmostEqual(slope, nu / (gamma - 1), delta=0.02)
            # pressure is nearly uniform in the core, a fraction of the post-shock value
            self.assertLess(abs(p[1] / p[0] - 1.0), 1e-3)

    def test_monotone_density(self):
        s = SedovSolution(2, 1.4)
        lam = np.linspace(0.0, 1.0, 2001)
        g, f, h = s.similarity(lam)
        self.assertTrue(np.all(np.diff(g) >= -1e-12))
        self.assertTrue(np.all(np.diff(f) > 0))


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/python3
"""Tests of the exact Riemann solver against Toro's tables 4.2/4.3 (tests 1-5),
vacuum cases, and integral conservation.  Run: /usr/bin/python3 test_exact_riemann.py"""
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import exact_riemann as er  # noqa: E402

G = 1.4

# Toro (3rd ed.) table 4.1 (data) and tables 4.2/4.3 (p*, u*, rho*L, rho*R), 5-6 digits.
TORO = {
    1: ((1.0, 0.0, 1.0), (0.125, 0.0, 0.1), 0.30313, 0.92745, 0.42632, 0.26557),
    2: ((1.0, -2.0, 0.4), (1.0, 2.0, 0.4), 0.00189, 0.00000, 0.02185, 0.02185),
    3: ((1.0, 0.0, 1000.0), (1.0, 0.0, 0.01), 460.894, 19.5975, 0.57506, 5.99924),
    4: ((1.0, 0.0, 0.01), (1.0, 0.0, 100.0), 46.0950, -6.19633, 5.99242, 0.57511),
    5: ((5.99924, 19.5975, 460.894), (5.99242, -6.19633, 46.0950), 1691.64, 8.68975, 14.2823, 31.0426),
}

# Liu & Liu (2003) shock tube, the book's SPH test case (and armando's Sod validation case)
LIU_LEFT, LIU_RIGHT, LIU_T = (1.0, 0.0, 1.0), (0.25, 0.0, 0.1795), 0.2


def close(a, b, rel, absolute=0.0):
    return abs(a - b) <= max(rel * abs(b), absolute)


class ToroTables(unittest.TestCase):
    def test_star_pressure_and_velocity(self):
        for n, (l, r, ps, us, _, _) in TORO.items():
            p, u = er.star_state(l, r, G)
            # tables are rounded to 5-6 significant digits
            self.assertTrue(close(p, ps, 2e-4, 1e-5), "test %d: p* %.6g vs %.6g" % (n, p, ps))
            self.assertTrue(close(u, us, 2e-4, 1e-5), "test %d: u* %.6g vs %.6g" % (n, u, us))

    def test_star_densities(self):
        # sample just left and right of the contact (S = u* -/+ eps)
        for n, (l, r, ps, us, rl, rr) in TORO.items():
            p, u = er.star_state(l, r, G)
            eps = 1e-7 * max(1.0, abs(u))
            rho, _, _ = er.sample(l, r, G, [u - eps, u + eps])
            self.assertTrue(close(rho[0], rl, 2e-4), "test %d: rho*L %.6g vs %.6g" % (n, rho[0], rl))
            self.assertTrue(close(rho[1], rr, 2e-4), "test %d: rho*R %.6g vs %.6g" % (n, rho[1], rr))

    def test_sod_profile_states(self):
        # Sod at t = 0.25, x0 = 0.5 (Toro fig. 4.7): far states untouched, plateau between
        l, r = TORO[1][0], TORO[1][1]
        x = np.array([0.0, 0.75, 0.8, 1.0])
        rho, u, p, e = er.solve(l, r, G, 0.5, 0.25, x)
        self.assertAlmostEqual(rho[0], 1.0)
        self.assertAlmostEqual(rho[-1], 0.125)
        self.assertAlmostEqual(p[1], 0.30313, places=4)  # between contact (0.73) and shock (0.94)
        self.assertAlmostEqual(u[2], 0.92745, places=4)
        self.assertAlmostEqual(e[0], 1.0 / (0.4 * 1.0))

    def test_rarefaction_fan_isentropic_and_invariant(self):
        # inside the left fan of Sod p/rho^gamma and u + 2c/(gamma-1) are constant
        l, r = TORO[1][0], TORO[1][1]
        s = np.linspace(-1.18, -0.08, 23)  # head at -1.183, tail at -0.070
        rho, u, p = er.sample(l, r, G, s)
        c = np.sqrt(G * p / rho)
        np.testing.assert_allclose(p / rho ** G, 1.0, rtol=1e-12)
        np.testing.assert_allclose(u + 2.0 * c / (G - 1.0), 2.0 * np.sqrt(G) / (G - 1.0), rtol=1e-12)
        np.testing.assert_allclose(u - c, s, rtol=0, atol=1e-12)  # characteristics through origin


class LiuShockTube(unittest.TestCase):
    def test_liu_star_state(self):
        p, u = er.star_state(LIU_LEFT, LIU_RIGHT, G)
        rho, _, _ = er.sample(LIU_LEFT, LIU_RIGHT, G, [u - 1e-9, u + 1e-9])
        print("\nLiu & Liu shock tube (gamma 1.4): p* = %.6f  u* = %.6f  rho*L = %.6f  rho*R = %.6f"
              % (p, u, rho[0], rho[1]))
        # consistency: both waves give the same u*
        self.assertGreater(p, LIU_RIGHT[2])  # right shock
        self.assertLess(p, LIU_LEFT[2])  # left rarefaction
        gas = er._Gas(G)
        fl, _ = er._f_k(gas, p, LIU_LEFT[0], LIU_LEFT[2], np.sqrt(G * LIU_LEFT[2] / LIU_LEFT[0]))
        fr, _ = er._f_k(gas, p, LIU_RIGHT[0], LIU_RIGHT[2], np.sqrt(G * LIU_RIGHT[2] / LIU_RIGHT[0]))
        self.assertAlmostEqual(fl + fr, 0.0, places=12)
        self.assertAlmostEqual(u, -fl, places=12)

    def test_liu_jump_conditions(self):
        # Rankine-Hugoniot across the right shock: mass and momentum fluxes in the shock frame
        p, u = er.star_state(LIU_LEFT, LIU_RIGHT, G)
        rr, _, pr = LIU_RIGHT
        rs = er.sample(LIU_LEFT, LIU_RIGHT, G, [u + 1e-9])[0][0]
        s = (rs * u) / (rs - rr)  # mass flux continuity with u_R = 0
        self.assertAlmostEqual(rs * (u - s), rr * (0.0 - s), places=10)
        self.assertAlmostEqual(rs * (u - s) ** 2 + p, rr * s ** 2 + pr, places=10)


class Vacuum(unittest.TestCase):
    def test_generated_vacuum_detected(self):
        l, r = (1.0, -5.0, 0.4), (1.0, 5.0, 0.4)
        with self.assertRaises(er.RiemannError):
            er.star_state(l, r, G)
        rho, u, p, e = er.solve(l, r, G, 0.0, 0.1, np.array([-1.0, 0.0, 1.0]))
        self.assertEqual(rho[1], 0.0)
        self.assertEqual(p[1], 0.0)
        self.assertEqual(e[1], 0.0)
        self.assertAlmostEqual(rho[0], 1.0)
        self.assertAlmostEqual(u[2], 5.0)

    def test_right_vacuum_front_speed(self):
        l, r = (1.0, 0.0, 1.0), (0.0, 0.0, 0.0)
        c = np.sqrt(G)
        front = 2.0 * c / (G - 1.0)
        rho, u, p = er.sample(l, r, G, [-c - 1e-6, 0.5 * front, front * (1 + 1e-6)])
        self.assertAlmostEqual(rho[0], 1.0)
        self.assertGreater(rho[1], 0.0)
        self.assertEqual(rho[2], 0.0)

    def test_left_vacuum_mirror(self):
        # mirror symmetry: left vacuum is the reflection of right vacuum
        s = np.linspace(-5, 5, 41)
        a = er.sample((1.0, 0.0, 1.0), (0.0, 0.0, 0.0), G, s)
        b = er.sample((0.0, 0.0, 0.0), (1.0, 0.0, 1.0), G, -s)
        np.testing.assert_allclose(a[0], b[0], atol=1e-13)
        np.testing.assert_allclose(a[1], -b[1], atol=1e-13)
        np.testing.assert_allclose(a[2], b[2], atol=1e-13)


def conserved_integrals(left, right, gamma, x0, t, a, b, n):
    """Midpoint-rule integrals of (rho, rho u, E) over [a, b]."""
    x = a + (np.arange(n) + 0.5) * (b - a) / n
    rho, u, p, e = er.solve(left, right, gamma, x0, t, x)
    dx = (b - a) / n
    return np.array([rho.sum(), (rho * u).sum(), (rho * (e + 0.5 * u * u)).sum()]) * dx


def flux(state, gamma):
    rho, u, p = state
    en = p / (gamma - 1.0) + 0.5 * rho * u * u
    return np.array([rho * u, rho * u * u + p, u * (en + p)])


def max_density(left, right, gamma, t, a, b, n):
    x = np.linspace(a, b, n)
    rho, u, p, e = er.solve(left, right, gamma, 0.0, t, x)
    return np.array([np.abs(rho).max(), np.abs(rho * u).max(), np.abs(rho * (e + 0.5 * u * u)).max()])


class Conservation(unittest.TestCase):
    def check(self, left, right, t, a=-5.0, b=5.0, n=100000):
        # d/dt of the integral = flux in at a - flux out at b (the far states are uniform
        # as long as no wave reaches the ends of [a, b])
        q0 = conserved_integrals(left, right, G, 0.0, 0.0, a, b, n)
        q1 = conserved_integrals(left, right, G, 0.0, t, a, b, n)
        expected = q0 + t * (flux(left, G) - flux(right, G))
        scale = np.abs(q0) + np.abs(expected)
        # midpoint rule across a jump errs by at most jump * dx/2; three waves, and the
        # largest conserved density bounds every jump
        dx = (b - a) / n
        tol = 3.0 * dx * max_density(left, right, G, t, a, b, n)
        err = np.abs(q1 - expected)
        self.assertTrue(np.all(err <= tol), "errors %s, tolerance %s, scale %s" % (err, tol, scale))
        return err / np.where(scale > 0.0, scale, 1.0)

    def test_liu_conservation(self):
        rel = self.check(LIU_LEFT, LIU_RIGHT, LIU_T)
        self.assertLess(rel.max(), 1e-4)

    def test_toro_conservation(self):
        for n, t in ((1, 0.25), (2, 0.15), (3, 0.012), (4, 0.035), (5, 0.035)):
            l, r = TORO[n][0], TORO[n][1]
            self.check(l, r, t)


if __name__ == "__main__":
    unittest.main(verbosity=2)

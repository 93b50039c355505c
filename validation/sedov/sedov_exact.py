#!/usr/bin/python3
"""Sedov-Taylor point-blast similarity solution (uniform ambient density rho0, zero
ambient pressure, ideal gas gamma) for planar (nu = 1), cylindrical (nu = 2) and
spherical (nu = 3) geometry.

Method: the similarity ODEs are integrated numerically with a fixed-step RK4 from the
shock (strong-shock Rankine-Hugoniot values) towards the centre.  With
    R(t) = xi0 (E t^2 / rho0)^(1/(nu+2)),  Rdot = alpha R / t,  alpha = 2/(nu+2),
    lambda = r / R,  u = Rdot f(lambda),  rho = rho0 g(lambda),  p = rho0 Rdot^2 h(lambda),
mass, momentum and entropy conservation become (' = d/dlambda, w = f - lambda,
delta = Rddot R / Rdot^2 = -nu/2):
    w g' + g f'          = -(nu-1) g f / lambda
    w f' + h' / g        = -delta f
    w (h' - gamma h g'/g) = -2 delta h
They are integrated in s = ln(lambda) with the unknowns (ln g, F = f/lambda, ln h), which
tend to constants / a power law at the centre, so equal steps in s stay accurate.  Inward
integration is unstable at the centre (F - 1/gamma grows like lambda^-nu), so it stops at
lambda_min (default 0.01) and the core uses the analytic limits F = 1/gamma, h = const,
g ~ lambda^(nu/(gamma-1)); the core holds < 1e-5 of the energy.  The blast energy
    E = sigma_nu rho0 Rdot^2 R^nu  I,   I = int_0^1 (g f^2/2 + h/(gamma-1)) lambda^(nu-1) dlambda,
sigma = 2 (planar: both sides of the plane, E per unit area), 2 pi (per unit length),
4 pi, gives xi0 = (alpha^2 sigma I)^(-1/(nu+2)).

Any consistent unit system works (SI: E in J, J/m or J/m^2 for nu = 3, 2, 1).
"""
import math

import numpy as np

__all__ = ["SedovSolution"]

SIGMA = {1: 2.0, 2: 2.0 * math.pi, 3: 4.0 * math.pi}


class SedovSolution:
    """Similarity profile for one (nu, gamma); evaluate with profiles(r, t, E, rho0)."""

    def __init__(self, nu, gamma, lambda_min=1e-2, steps=4000):
        if nu not in SIGMA:
            raise ValueError("nu (dimension) must be 1, 2 or 3, got %r" % nu)
        if gamma <= 1.0:
            raise ValueError("gamma must be > 1")
        self.nu, self.gamma = int(nu), float(gamma)
        self.alpha = 2.0 / (nu + 2.0)
        self._integrate(lambda_min, steps)
        self.energy_integral = self._energy_integral()
        self.xi0 = (self.alpha ** 2 * SIGMA[self.nu] * self.energy_integral) ** (-1.0 / (self.nu + 2.0))

    # --- similarity ODEs -------------------------------------------------------------
    def _rhs(self, s, y):
        lng, F, lnh = y
        lam = math.exp(s)
        g, h = math.exp(lng), math.exp(lnh)
        gam, nu = self.gamma, self.nu
        delta = -0.5 * nu
        Z = g * lam * lam / h  # = gamma (lambda Rdot / c)^2: sonic where Z (F-1)^2 = gamma
        den = Z * (F - 1.0) ** 2 - gam
        fp = (-delta * Z * F * (F - 1.0) + 2.0 * delta + gam * (nu - 1.0) * F) / den  # df/dlambda
        div = fp + (nu - 1.0) * F  # similarity divergence of u
        return (-div / (F - 1.0), fp - F, (-2.0 * delta - gam * div) / (F - 1.0))

    def _integrate(self, lambda_min, steps):
        gam = self.gamma
        # strong shock: u2 = 2 D/(g+1), rho2 = rho0 (g+1)/(g-1), p2 = 2 rho0 D^2/(g+1)
        y = np.array([math.log((gam + 1.0) / (gam - 1.0)), 2.0 / (gam + 1.0), math.log(2.0 / (gam + 1.0))])
        s_end = math.log(lambda_min)
        ds = s_end / steps
        s_grid = np.linspace(0.0, s_end, steps + 1)
        ys = np.empty((steps + 1, 3))
        ys[0] = y
        f = self._rhs
        old = np.seterr(over="raise", invalid="raise")
        try:
            self._rk4(f, y, ys, s_grid, ds, steps)
        except (OverflowError, FloatingPointError, ValueError, ZeroDivisionError) as exc:
            raise RuntimeError("Sedov ODE integration failed (nu=%d, gamma=%g): %s; try a larger "
                               "lambda_min" % (self.nu, gam, exc))
        finally:
            np.seterr(**old)
        ys = self._ys
        if not np.all(np.isfinite(ys)):
            raise RuntimeError("Sedov ODE integration failed (nu=%d, gamma=%g)" % (self.nu, gam))
        self._s = s_grid
        self._lam = np.exp(s_grid)
        self._g = np.exp(ys[:, 0])
        self._F = ys[:, 1]
        self._h = np.exp(ys[:, 2])
        # density power law in the core: with F = 1/gamma, continuity gives
        # d ln g / d ln lambda = nu / (gamma - 1)
        self._k = self.nu / (gam - 1.0)

    def _rk4(self, f, y, ys, s_grid, ds, steps):
        for i in range(steps):
            s = s_grid[i]
            k1 = np.array(f(s, y))
            k2 = np.array(f(s + 0.5 * ds, y + 0.5 * ds * k1))
            k3 = np.array(f(s + 0.5 * ds, y + 0.5 * ds * k2))
            k4 = np.array(f(s + ds, y + ds * k3))
            y = y + ds / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
            ys[i + 1] = y
        self._ys = ys

    def _energy_integral(self):
        lam, g, h = self._lam, self._g, self._h
        f = self._F * lam
        # d lambda = lambda ds; Simpson in s (steps is even)
        integrand = (0.5 * g * f * f + h / (self.gamma - 1.0)) * lam ** self.nu
        ds = self._s[1] - self._s[0]
        n = len(integrand) - 1
        if n % 2:
            raise ValueError("steps must be even")
        simpson = ds / 3.0 * (integrand[0] + integrand[-1] + 4.0 * integrand[1:-1:2].sum()
                              + 2.0 * integrand[2:-1:2].sum())
        # the grid runs from lambda = 1 down, so ds < 0.  Core below lambda_min: uniform
        # pressure h_c and kinetic energy of g_m (l/l_m)^k (l/gamma)^2 / 2
        lm, gm, k, nu = lam[-1], g[-1], self._k, self.nu
        core = (h[-1] / (self.gamma - 1.0) * lm ** nu / nu
                + 0.5 * gm / self.gamma ** 2 * lm ** (nu + 2) / (k + nu + 2.0))
        return -simpson + core

    # --- dimensionless profiles --------------------------------------------------------
    def similarity(self, lam):
        """(g, f, h) at lambda = r/R (arrays); ambient (1, 0, 0) outside the shock."""
        lam = np.atleast_1d(np.asarray(lam, dtype=float))
        lam_inc, g_inc = self._lam[::-1], self._g[::-1]
        F_inc, h_inc = self._F[::-1], self._h[::-1]
        a = np.abs(lam)
        inside = a <= 1.0
        # interpolate ln g (it is a power law near the centre); inside lambda_min use the
        # analytic central limits: F = 1/gamma, h = h_c, g = g_m (lambda/lambda_m)^k
        lm = lam_inc[0]
        core = a < lm
        with np.errstate(divide="ignore"):
            g = np.where(core, g_inc[0] * (np.maximum(a, 1e-300) / lm) ** self._k,
                         np.exp(np.interp(a, lam_inc, np.log(g_inc))))
        f = np.where(core, a / self.gamma, a * np.interp(a, lam_inc, F_inc))
        h = np.where(core, h_inc[0], np.interp(a, lam_inc, h_inc))
        return (np.where(inside, g, 1.0), np.where(inside, f, 0.0), np.where(inside, h, 0.0))

    # --- dimensional -----------------------------------------------------------------
    def shock_radius(self, t, E, rho0):
        return self.xi0 * (E * t * t / rho0) ** (1.0 / (self.nu + 2.0))

    def shock_speed(self, t, E, rho0):
        return self.alpha * self.shock_radius(t, E, rho0) / t

    def post_shock(self, t, E, rho0):
        """Strong-shock Rankine-Hugoniot state (rho, u, p) just behind the shock."""
        D, gam = self.shock_speed(t, E, rho0), self.gamma
        return rho0 * (gam + 1.0) / (gam - 1.0), 2.0 * D / (gam + 1.0), 2.0 * rho0 * D * D / (gam + 1.0)

    def profiles(self, r, t, E, rho0, p0=0.0):
        """rho, u (radial), p, e at radius r (array), time t > 0.  p0 (ambient pressure,
        ignored by the strong-shock solution) is only added outside the shock."""
        R = self.shock_radius(t, E, rho0)
        D = self.alpha * R / t
        g, f, h = self.similarity(np.asarray(r, dtype=float) / R)
        rho = rho0 * g
        u = D * f
        p = rho0 * D * D * h
        p = np.where(np.asarray(r) > R, p0, p)
        with np.errstate(divide="ignore", invalid="ignore"):
            e = np.where(rho > 0.0, p / ((self.gamma - 1.0) * np.where(rho > 0, rho, 1.0)), 0.0)
        return rho, u, p, e

    def central_limits(self):
        """(u/(r/t), p(0)/p_shock) at the centre: u -> alpha r/(gamma t) analytically."""
        return self.alpha * self._F[-1], self._h[-1] / self._h[0]


def xi0(nu, gamma):
    return SedovSolution(nu, gamma).xi0


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description="Sedov-Taylor constants and profiles")
    ap.add_argument("--dim", type=int, default=3)
    ap.add_argument("--gamma", type=float, default=1.4)
    ap.add_argument("--E", type=float, default=1.0)
    ap.add_argument("--rho0", type=float, default=1.0)
    ap.add_argument("--t", type=float, default=1.0)
    ap.add_argument("--n", type=int, default=0, help="print n profile points (0: constants only)")
    a = ap.parse_args()
    sol = SedovSolution(a.dim, a.gamma)
    R = sol.shock_radius(a.t, a.E, a.rho0)
    print("# nu=%d gamma=%g  I=%.6f  xi0=%.5f  alpha_KT=%.5f  R(t)=%.6g"
          % (a.dim, a.gamma, sol.energy_integral, sol.xi0, sol.xi0 ** -(a.dim + 2), R))
    if a.n:
        r = np.linspace(0, 1.2 * R, a.n)
        rho, u, p, e = sol.profiles(r, a.t, a.E, a.rho0)
        print("r,rho,u,p,e")
        for row in zip(r, rho, u, p, e):
            print(",".join("%.8g" % q for q in row))

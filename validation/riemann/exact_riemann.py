#!/usr/bin/python3
"""Exact Riemann solver for the 1D Euler equations of an ideal gas.

Follows the structure of Toro, "Riemann Solvers and Numerical Methods for Fluid
Dynamics" (3rd ed.), chapter 4: the pressure function f(p) = f_L(p) + f_R(p) + du,
whose root is the star-region pressure p*, found by Newton iteration; then the
self-similar solution is sampled at S = (x - x0)/t.  Initial vacuum on either side
and vacuum generated between two strong rarefactions are handled (Toro 4.6).

Units are whatever the caller uses consistently (SI or dimensionless); e is the
specific internal energy p / ((gamma - 1) rho).

Public API:
    star_state(left, right, gamma) -> (p_star, u_star)
    solve(left, right, gamma, x0, t, x_array) -> (rho, u, p, e)   numpy arrays
"""
import math

import numpy as np

__all__ = ["star_state", "solve", "sample", "RiemannError"]


class RiemannError(ValueError):
    pass


class _Gas:
    """Constants of Toro eq. (4.7)-(4.8) that depend only on gamma."""

    def __init__(self, gamma):
        if gamma <= 1.0:
            raise RiemannError("gamma must be > 1, got %r" % gamma)
        g = gamma
        self.g = g
        self.g1 = (g - 1.0) / (2.0 * g)
        self.g2 = (g + 1.0) / (2.0 * g)
        self.g3 = 2.0 * g / (g - 1.0)
        self.g4 = 2.0 / (g - 1.0)
        self.g5 = 2.0 / (g + 1.0)
        self.g6 = (g - 1.0) / (g + 1.0)
        self.g7 = (g - 1.0) / 2.0


def _sound(gas, rho, p):
    return math.sqrt(gas.g * p / rho) if rho > 0.0 else 0.0


def _f_k(gas, p, rho_k, p_k, c_k):
    """Toro (4.6)/(4.7): velocity change across the K wave and its derivative."""
    if p > p_k:  # shock: Rankine-Hugoniot
        a_k = gas.g5 / rho_k
        b_k = gas.g6 * p_k
        q = math.sqrt(a_k / (p + b_k))
        f = (p - p_k) * q
        df = q * (1.0 - 0.5 * (p - p_k) / (b_k + p))
    else:  # rarefaction: isentropic, Riemann invariant
        pr = p / p_k
        f = gas.g4 * c_k * (pr ** gas.g1 - 1.0)
        df = (1.0 / (rho_k * c_k)) * pr ** (-gas.g2)
    return f, df


def _guess(gas, rl, ul, pl, cl, rr, ur, pr, cr):
    """Adaptive initial guess (Toro 9.5.1): PVRS when the pressure ratio is mild,
    two-rarefaction or two-shock approximations otherwise.  Only speeds up Newton."""
    q_user = 2.0
    p_pv = 0.5 * (pl + pr) - 0.125 * (ur - ul) * (rl + rr) * (cl + cr)
    p_pv = max(0.0, p_pv)
    p_min, p_max = min(pl, pr), max(pl, pr)
    if p_max / p_min <= q_user and p_min <= p_pv <= p_max:
        return p_pv
    if p_pv < p_min:
        # two-rarefaction approximation (exact when both waves are rarefactions)
        pq = (pl / pr) ** gas.g1
        um = (pq * ul / cl + ur / cr + gas.g4 * (pq - 1.0)) / (pq / cl + 1.0 / cr)
        ptl = 1.0 + gas.g7 * (ul - um) / cl
        ptr = 1.0 + gas.g7 * (um - ur) / cr
        return 0.5 * (pl * ptl ** gas.g3 + pr * ptr ** gas.g3)
    # two-shock approximation with the PVRS pressure as the estimate
    gel = math.sqrt((gas.g5 / rl) / (gas.g6 * pl + p_pv))
    ger = math.sqrt((gas.g5 / rr) / (gas.g6 * pr + p_pv))
    return (gel * pl + ger * pr - (ur - ul)) / (gel + ger)


def _check_state(name, state):
    rho, u, p = (float(v) for v in state)
    if rho < 0.0 or p < 0.0:
        raise RiemannError("%s state has negative density or pressure: %r" % (name, state))
    return rho, u, p


def star_state(left, right, gamma, tol=1e-12, max_iter=100):
    """Return (p*, u*) of the star region.  Raises RiemannError when the data
    generate vacuum (no star region) or when a side is vacuum."""
    gas = _Gas(gamma)
    rl, ul, pl = _check_state("left", left)
    rr, ur, pr = _check_state("right", right)
    if rl == 0.0 or rr == 0.0 or pl == 0.0 or pr == 0.0:
        raise RiemannError("a side is vacuum (rho = 0 or p = 0): no star region")
    cl, cr = _sound(gas, rl, pl), _sound(gas, rr, pr)
    du = ur - ul
    # pressure positivity condition, Toro (4.40): otherwise vacuum is generated
    if gas.g4 * (cl + cr) <= du:
        raise RiemannError("the initial data generate vacuum: du = %g >= %g"
                           % (du, gas.g4 * (cl + cr)))
    p = max(_guess(gas, rl, ul, pl, cl, rr, ur, pr, cr), 1e-14 * (pl + pr))
    for _ in range(max_iter):
        fl, dfl = _f_k(gas, p, rl, pl, cl)
        fr, dfr = _f_k(gas, p, rr, pr, cr)
        p_new = p - (fl + fr + du) / (dfl + dfr)
        if p_new < 0.0:
            # Newton overshot below zero (strong rarefactions): halve instead;
            # f is monotone increasing and concave so this still converges.
            p_new = 0.5 * p
        change = 2.0 * abs(p_new - p) / (p_new + p)
        p = p_new
        if change < tol:
            break
    else:
        raise RiemannError("Newton iteration for p* did not converge")
    fl, _ = _f_k(gas, p, rl, pl, cl)
    fr, _ = _f_k(gas, p, rr, pr, cr)
    u = 0.5 * (ul + ur) + 0.5 * (fr - fl)
    return p, u


def _fan_left(gas, s, rl, ul, pl, cl):
    """State inside a left rarefaction fan at speed s, Toro (4.56)."""
    c = gas.g5 * (cl + gas.g7 * (ul - s))
    rho = rl * (c / cl) ** gas.g4
    return rho, gas.g5 * (cl + gas.g7 * ul + s), pl * (c / cl) ** gas.g3


def _fan_right(gas, s, rr, ur, pr, cr):
    """State inside a right rarefaction fan at speed s, Toro (4.63)."""
    c = gas.g5 * (cr - gas.g7 * (ur - s))
    rho = rr * (c / cr) ** gas.g4
    return rho, gas.g5 * (-cr + gas.g7 * ur + s), pr * (c / cr) ** gas.g3


def _sample_vacuum(gas, s, left, right):
    """Sampling with vacuum on one side or generated in the middle (Toro 4.6)."""
    rl, ul, pl = left
    rr, ur, pr = right
    left_vac = rl == 0.0 or pl == 0.0
    right_vac = rr == 0.0 or pr == 0.0
    if left_vac and right_vac:
        return 0.0, 0.0, 0.0
    if right_vac:
        cl = _sound(gas, rl, pl)
        s_head, s_tail = ul - cl, ul + gas.g4 * cl  # tail = vacuum front
        if s <= s_head:
            return rl, ul, pl
        if s < s_tail:
            return _fan_left(gas, s, rl, ul, pl, cl)
        return 0.0, 0.0, 0.0
    if left_vac:
        cr = _sound(gas, rr, pr)
        s_head, s_tail = ur + cr, ur - gas.g4 * cr
        if s >= s_head:
            return rr, ur, pr
        if s > s_tail:
            return _fan_right(gas, s, rr, ur, pr, cr)
        return 0.0, 0.0, 0.0
    # vacuum generated between two rarefactions
    cl, cr = _sound(gas, rl, pl), _sound(gas, rr, pr)
    s_l_front = ul + gas.g4 * cl
    s_r_front = ur - gas.g4 * cr
    if s <= s_l_front:
        if s <= ul - cl:
            return rl, ul, pl
        return _fan_left(gas, s, rl, ul, pl, cl)
    if s >= s_r_front:
        if s >= ur + cr:
            return rr, ur, pr
        return _fan_right(gas, s, rr, ur, pr, cr)
    return 0.0, 0.0, 0.0


def _sample_star(gas, s, left, right, p_star, u_star):
    """Sampling of the wave pattern with a star region (Toro 4.5)."""
    rl, ul, pl = left
    rr, ur, pr = right
    if s <= u_star:  # left of the contact
        cl = _sound(gas, rl, pl)
        if p_star > pl:  # left shock, speed Toro (4.52)
            s_l = ul - cl * math.sqrt(gas.g2 * p_star / pl + gas.g1)
            if s <= s_l:
                return rl, ul, pl
            ratio = p_star / pl
            return rl * (ratio + gas.g6) / (ratio * gas.g6 + 1.0), u_star, p_star
        # left rarefaction
        c_star = cl * (p_star / pl) ** gas.g1
        s_head, s_tail = ul - cl, u_star - c_star
        if s <= s_head:
            return rl, ul, pl
        if s >= s_tail:
            return rl * (p_star / pl) ** (1.0 / gas.g), u_star, p_star
        return _fan_left(gas, s, rl, ul, pl, cl)
    cr = _sound(gas, rr, pr)
    if p_star > pr:  # right shock
        s_r = ur + cr * math.sqrt(gas.g2 * p_star / pr + gas.g1)
        if s >= s_r:
            return rr, ur, pr
        ratio = p_star / pr
        return rr * (ratio + gas.g6) / (ratio * gas.g6 + 1.0), u_star, p_star
    c_star = cr * (p_star / pr) ** gas.g1
    s_head, s_tail = ur + cr, u_star + c_star
    if s >= s_head:
        return rr, ur, pr
    if s <= s_tail:
        return rr * (p_star / pr) ** (1.0 / gas.g), u_star, p_star
    return _fan_right(gas, s, rr, ur, pr, cr)


def sample(left, right, gamma, s_array):
    """(rho, u, p) of the self-similar solution at speeds S = (x - x0)/t."""
    gas = _Gas(gamma)
    left = _check_state("left", left)
    right = _check_state("right", right)
    s_array = np.atleast_1d(np.asarray(s_array, dtype=float))
    vacuum = (left[0] == 0.0 or left[2] == 0.0 or right[0] == 0.0 or right[2] == 0.0
              or gas.g4 * (_sound(gas, left[0], left[2]) + _sound(gas, right[0], right[2]))
              <= right[1] - left[1])
    if vacuum:
        rows = [_sample_vacuum(gas, s, left, right) for s in s_array]
    else:
        p_star, u_star = star_state(left, right, gamma)
        rows = [_sample_star(gas, s, left, right, p_star, u_star) for s in s_array]
    out = np.array(rows, dtype=float).reshape(-1, 3)
    return out[:, 0], out[:, 1], out[:, 2]


def solve(left, right, gamma, x0, t, x_array):
    """Exact solution at time t of the Riemann problem with the discontinuity at x0.

    left, right: (rho, u, p) tuples.  Returns numpy arrays rho, u, p, e (e = specific
    internal energy, 0 in vacuum).  At t = 0 the initial data are returned."""
    x = np.atleast_1d(np.asarray(x_array, dtype=float))
    if t < 0.0:
        raise RiemannError("t must be >= 0")
    if t == 0.0:
        lft = x < x0
        rho = np.where(lft, left[0], right[0]).astype(float)
        u = np.where(lft, left[1], right[1]).astype(float)
        p = np.where(lft, left[2], right[2]).astype(float)
    else:
        rho, u, p = sample(left, right, gamma, (x - x0) / t)
    with np.errstate(divide="ignore", invalid="ignore"):
        e = np.where(rho > 0.0, p / ((gamma - 1.0) * np.where(rho > 0.0, rho, 1.0)), 0.0)
    return rho, u, p, e


if __name__ == "__main__":
    import argparse

    ap = argparse.ArgumentParser(description="Exact 1D Euler Riemann solution (ideal gas)")
    ap.add_argument("--left", type=float, nargs=3, default=[1.0, 0.0, 1.0], metavar=("RHO", "U", "P"))
    ap.add_argument("--right", type=float, nargs=3, default=[0.25, 0.0, 0.1795], metavar=("RHO", "U", "P"))
    ap.add_argument("--gamma", type=float, default=1.4)
    ap.add_argument("--x0", type=float, default=0.0)
    ap.add_argument("--t", type=float, default=0.2)
    ap.add_argument("--xmin", type=float, default=-0.6)
    ap.add_argument("--xmax", type=float, default=0.6)
    ap.add_argument("--n", type=int, default=241)
    a = ap.parse_args()
    try:
        ps, us = star_state(a.left, a.right, a.gamma)
        print("# p* = %.6g  u* = %.6g" % (ps, us))
    except RiemannError as exc:
        print("# %s" % exc)
    xs = np.linspace(a.xmin, a.xmax, a.n)
    r, v, pp, ee = solve(a.left, a.right, a.gamma, a.x0, a.t, xs)
    print("x,rho,u,p,e")
    for row in zip(xs, r, v, pp, ee):
        print(",".join("%.8g" % q for q in row))

#!/usr/bin/python3
"""Compare armando snapshots of the planar thermal shock (configs/thermal_shock_1d.yaml).

A Gaussian of specific energy e(x) = e_peak exp(-x^2 / (2 sigma^2)) is deposited instantly in a
material at rest at rho0; heated at constant volume it holds p = Gamma0 rho0 e (Mie-Grueneisen),
which splits into two pulses of half that amplitude, one running each way. Once the pulses have
left the heated zone each is a simple wave in the cold material: it moves along the isentrope
through (rho0, e = 0), every value of p travelling at c(p) + u(p), with u(p) = int dp/(rho c).
Checked per snapshot and per pulse:
  amplitude   p_peak / (Gamma0 rho0 e_peak / 2) within --max-amplitude-error of 1;
  impedance   u / (p / (rho c)) at the peak within --max-impedance-error of 1 (linear acoustics;
              the exact simple wave gives 1.024 at 3.7e8 Pa in mercury, recorded as a metric);
and between consecutive snapshots the peak's speed within --max-speed-error of c + u at the
peak's pressure (c0 + 2 s u_p to first order in u_p; recorded beside c0 and the weak-shock speed
c0 + s u_p). The shock EOS parameters default to mercury as in the 2008 report.

Exit status: 0 all checks pass, 1 a check fails, 2 the input cannot be read."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


class ShockEos:
    """The shock (linear U_s-u_p Hugoniot) Mie-Grueneisen EOS, as plugins/eos/shock.cpp."""

    def __init__(self, rho0, c0, gamma0, s):
        self.rho0, self.c0, self.g0, self.s = rho0, c0, gamma0, s

    def pressure(self, rho, e):
        mu = rho / self.rho0 - 1.0
        d = 1.0 - (self.s - 1.0) * mu
        return self.rho0 * self.c0 ** 2 * (mu + (1.0 - 0.5 * self.g0) * mu * mu) / d ** 2 + \
            self.g0 * self.rho0 * e

    def sound_speed(self, rho, e):
        mu = rho / self.rho0 - 1.0
        d = 1.0 - (self.s - 1.0) * mu
        f = mu + (1.0 - 0.5 * self.g0) * mu * mu
        dp_dmu = self.rho0 * self.c0 ** 2 / d ** 2 * (1.0 + (2.0 - self.g0) * mu + 2.0 * (self.s - 1.0) * f / d)
        p = self.pressure(rho, e)
        return np.sqrt(dp_dmu / self.rho0 + p / rho ** 2 * self.g0 * self.rho0)

    def isentrope(self, mu_max=0.05, n=20001):
        """Tables along the isentrope through (rho0, 0): rho, e, p, c, u (simple-wave velocity)."""
        rho = self.rho0 * (1.0 + np.linspace(0.0, mu_max, n))
        e = np.zeros(n)
        for i in range(1, n):  # de/drho = p/rho^2, Heun
            dr = rho[i] - rho[i - 1]
            k1 = self.pressure(rho[i - 1], e[i - 1]) / rho[i - 1] ** 2
            k2 = self.pressure(rho[i], e[i - 1] + dr * k1) / rho[i] ** 2
            e[i] = e[i - 1] + 0.5 * dr * (k1 + k2)
        p = self.pressure(rho, e)
        c = self.sound_speed(rho, e)
        g = c / rho
        u = np.concatenate([[0.0], np.cumsum(0.5 * (g[1:] + g[:-1]) * np.diff(rho))])
        return {"rho": rho, "e": e, "p": p, "c": c, "u": u}


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="+", help="1D CSV snapshots (x, vx, rho, p, c), in time order")
    ap.add_argument("--t", type=float, nargs="+", required=True, help="time of each snapshot [s]")
    ap.add_argument("--rho0", type=float, default=13540.0)
    ap.add_argument("--c0", type=float, default=1490.0)
    ap.add_argument("--gamma0", type=float, default=1.96)
    ap.add_argument("--s", type=float, default=2.047)
    ap.add_argument("--e-peak", type=float, default=27800.0, help="peak deposited energy [J/kg]")
    ap.add_argument("--sigma", type=float, default=1.0e-3, help="deposit's standard deviation [m]")
    ap.add_argument("--x0", type=float, default=0.0, help="deposit's centre [m]")
    ap.add_argument("--max-amplitude-error", type=float, default=0.05)
    ap.add_argument("--max-impedance-error", type=float, default=0.05)
    ap.add_argument("--max-speed-error", type=float, default=0.01)
    ap.add_argument("--plot", help="write a PNG: pressure profiles and u against p/(rho c)")
    ap.add_argument("--json", help="write the metrics as JSON")
    ap.add_argument("--case", default="thermal_shock_1d", help="case name recorded in the JSON")
    return ap.parse_args(argv)


def peak(x, y):
    """Location and value of the maximum of y(x), refined by a parabola through 3 points."""
    i = int(np.argmax(y))
    if i == 0 or i == len(y) - 1:
        return x[i], y[i]
    y0, y1, y2 = y[i - 1], y[i], y[i + 1]
    den = y0 - 2.0 * y1 + y2
    d = 0.5 * (y0 - y2) / den if den != 0 else 0.0
    h = 0.5 * (x[i + 1] - x[i - 1])
    return x[i] + d * h, y1 - 0.25 * (y0 - y2) * d


def pulses(snap, x0):
    """Both pulses of one snapshot: {side: dict(x, p, u, rho, c)} at the pressure peak."""
    order = np.argsort(snap["x"])
    x = snap["x"][order]
    cols = {k: snap[k][order] for k in ("p", "vx", "rho", "c")}
    out = {}
    for side, sign in (("right", 1.0), ("left", -1.0)):
        m = sign * (x - x0) > 0
        if m.sum() < 3:
            raise SnapshotError("no particles on the %s of x0 = %g" % (side, x0))
        xs = x[m]
        xp, pp = peak(xs, cols["p"][m])
        at = {k: float(np.interp(xp, xs, cols[k][m])) for k in ("vx", "rho", "c")}
        out[side] = {"x": float(xp), "p": float(pp), "u": sign * at["vx"], "rho": at["rho"], "c": at["c"]}
    return out


def plot(path, snaps, times, a, amp):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9, 7.5))
    g = lambda x: np.exp(-0.5 * ((x - a.x0) / a.sigma) ** 2)  # noqa: E731
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, (snap, t) in enumerate(zip(snaps, times)):
        o = np.argsort(snap["x"])
        x, p, u = snap["x"][o], snap["p"][o], snap["vx"][o]
        col = colours[k % len(colours)]
        ax1.plot(x * 1e3, p / (2 * amp), ".", ms=2.5, color=col, label="armando, t = %.3g us" % (t * 1e6))
        lin = 0.5 * (g(x - a.c0 * t) + g(x + a.c0 * t))
        ax1.plot(x * 1e3, lin, "--", lw=0.9, color=col, label="linear acoustics (c0), t = %.3g us" % (t * 1e6))
        zc = snap["rho"][o] * snap["c"][o]
        ax2.plot(x * 1e3, u, "-", lw=1.2, color=col, label="u, t = %.3g us" % (t * 1e6))
        ax2.plot(x * 1e3, np.sign(x - a.x0) * p / zc, ":", lw=1.2, color=col,
                 label="p/(rho c), t = %.3g us" % (t * 1e6))
    ax1.axhline(0.5, color="0.6", lw=0.8)
    ax1.set_ylabel("p / (Gamma0 rho0 e_peak)")
    ax1.set_title("%s: thermal shock, sigma = %g mm, e_peak = %g J/kg" % (a.case, a.sigma * 1e3, a.e_peak))
    ax1.legend(fontsize=7, loc="upper right")
    ax1.grid(alpha=0.3)
    ax2.set_xlabel("x [mm]")
    ax2.set_ylabel("velocity [m/s]")
    ax2.legend(fontsize=7, loc="upper right", ncol=2)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    if len(a.t) != len(a.csv):
        print("compare_thermal_shock: error: %d snapshots but %d times" % (len(a.csv), len(a.t)), file=sys.stderr)
        return 2
    try:
        snaps = []
        for path in a.csv:
            s = read_csv(path)
            require(s, path, "x", "vx", "rho", "p", "c")
            snaps.append(s)
        found = [pulses(s, a.x0) for s in snaps]
    except SnapshotError as exc:
        print("compare_thermal_shock: error: %s" % exc, file=sys.stderr)
        return 2

    eos = ShockEos(a.rho0, a.c0, a.gamma0, a.s)
    ise = eos.isentrope()
    amp = 0.5 * a.gamma0 * a.rho0 * a.e_peak  # half the initial peak pressure

    def on_isentrope(p):
        return {k: float(np.interp(p, ise["p"], ise[k])) for k in ("u", "c", "rho")}

    m, checks = {"half_amplitude_Pa": amp}, []
    for t, f in zip(a.t, found):
        tag = "%.3gus" % (t * 1e6)
        for side, q in f.items():
            key = "%s_%s" % (side, tag)
            sw = on_isentrope(q["p"])
            ratio = q["p"] / amp
            imp = q["u"] / (q["p"] / (q["rho"] * q["c"]))
            m["amplitude_ratio_" + key] = ratio
            m["peak_x_" + key] = q["x"]
            m["peak_x_over_c0_t_" + key] = abs(q["x"] - a.x0) / (a.c0 * t)
            m["impedance_ratio_" + key] = imp
            m["simple_wave_u_ratio_" + key] = q["u"] / sw["u"]
            checks.append(mx.check("amplitude_error_" + key, abs(ratio - 1.0), a.max_amplitude_error))
            checks.append(mx.check("impedance_error_" + key, abs(imp - 1.0), a.max_impedance_error))
    for k in range(1, len(found)):
        dt = a.t[k] - a.t[k - 1]
        tag = "%.3g-%.3gus" % (a.t[k - 1] * 1e6, a.t[k] * 1e6)
        for side in ("right", "left"):
            q0, q1 = found[k - 1][side], found[k][side]
            speed = abs(q1["x"] - q0["x"]) / dt
            s0, s1 = on_isentrope(q0["p"]), on_isentrope(q1["p"])
            expect = 0.5 * ((s0["c"] + s0["u"]) + (s1["c"] + s1["u"]))
            up = 0.5 * (s0["u"] + s1["u"])
            key = "%s_%s" % (side, tag)
            m["peak_speed_" + key] = speed
            m["expected_peak_speed_" + key] = expect
            m["weak_shock_speed_" + key] = a.c0 + a.s * up
            checks.append(mx.check("speed_error_" + key, abs(speed / expect - 1.0), a.max_speed_error))

    plots = []
    if a.plot:
        plot(a.plot, snaps, a.t, a, amp)
        plots.append(a.plot)
    if a.json:
        params = {"t": a.t, "rho0": a.rho0, "c0": a.c0, "gamma0": a.gamma0, "s": a.s,
                  "e_peak": a.e_peak, "sigma": a.sigma, "x0": a.x0}
        mx.write(a.json, a.case, "validation/thermal_shock/compare_thermal_shock.py", a.csv[-1], params, m,
                 checks, plots)
    for k, v in m.items():
        print("%-44s %.6g" % (k, v))
    bad = [c for c in checks if not c["pass"]]
    for c in checks:
        print("%-4s %-40s %.4g (tol %.4g)" % ("ok" if c["pass"] else "FAIL", c["metric"], c["value"], c["tolerance"]))
    if bad:
        print("compare_thermal_shock: FAIL: %d of %d checks" % (len(bad), len(checks)))
        return 1
    print("compare_thermal_shock: PASS: %d checks" % len(checks))
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Compare a 1D symmetric-impact (piston) run with the shock Hugoniot U_s = c0 + s u_p.

Two columns meet at x = 0 with velocities +u_p (left) and -u_p (right): x = 0 is a rigid
wall by symmetry, and each half is the piston problem in the piston's frame.  Exact
(Rankine-Hugoniot, material ahead at rho0, p = 0, e = 0):
  U_s = c0 + s u_p,  rho1 = rho0 U_s / (U_s - u_p),  p1 = rho0 U_s u_p,  e1 = u_p^2/2,
and the fronts move out at U_s - u_p in the lab frame with the shocked material at rest.

Run: each front is where rho crosses (rho0 + rho1)/2, the outermost crossing on its side
(linear interpolation between particles); U_s = u_p + the mean speed of the two fronts
between the first and the last snapshot (which removes the start-up offset).  The plateau
is the mean over particles with 0.25 x_s < |x| < 0.75 x_s in the last snapshot (away from
the front and from the wall-heating spot at x = 0).

Checks: |U_s,run / U_s - 1|, |p1,run / p1 - 1| and the compression error
|rho1,run - rho1| / (rho1 - rho0), each against its tolerance.
Exit status: 0 pass, 1 fail, 2 bad input."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="+", help="two or more snapshots (1D: x, vx, rho, p, e)")
    ap.add_argument("--t", type=float, nargs="+", required=True, help="time of each snapshot since impact (s)")
    ap.add_argument("--rho0", type=float, required=True, help="unshocked density (kg/m^3)")
    ap.add_argument("--c0", type=float, required=True, help="Hugoniot intercept (m/s)")
    ap.add_argument("--s", type=float, required=True, help="Hugoniot slope")
    ap.add_argument("--up", type=float, required=True, help="particle velocity jump u_p (m/s)")
    ap.add_argument("--max-us-error", type=float, default=0.02, help="tolerance on U_s (relative, default 0.02)")
    ap.add_argument("--max-p-error", type=float, default=0.02, help="tolerance on p1 (relative, default 0.02)")
    ap.add_argument("--max-compression-error", type=float, default=0.02,
                    help="tolerance on |rho1,run - rho1|/(rho1 - rho0) (default 0.02)")
    mx.add_output_args(ap, "hugoniot", "write a PNG (rho, p, v profiles against the exact jump)")
    return ap.parse_args(argv)


def exact_state(a):
    us = a.c0 + a.s * a.up
    return {"us": us, "rho1": a.rho0 * us / (us - a.up), "p1": a.rho0 * us * a.up, "e1": 0.5 * a.up ** 2}


def crossing(x, rho, level, side):
    """Outermost x on one side (-1 left, +1 right) where rho crosses level."""
    sel = x * side >= 0
    xs, rs = x[sel], rho[sel]
    order = np.argsort(xs * side)[::-1]          # outermost first
    xs, rs = xs[order], rs[order]
    above = rs >= level
    if not above.any() or above[0]:
        return float("nan")
    k = int(np.argmax(above))                     # first particle behind the front
    x0, x1, r0, r1 = xs[k - 1], xs[k], rs[k - 1], rs[k]
    return float(x0 + (level - r0) * (x1 - x0) / (r1 - r0))


def load(path):
    snap = read_csv(path)
    require(snap, path, "x", "rho", "p")
    o = np.argsort(snap["x"])
    return {k: snap[k][o] for k in ("x", "rho", "p", "vx", "e") if k in snap}


def plot(path, snaps, times, ex, a, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    keys = (("rho", "density [kg/m$^3$]", ex["rho1"], a.rho0, 1.0),
            ("p", "pressure [GPa]", ex["p1"], 0.0, 1e-9),
            ("vx", "velocity [m/s]", 0.0, a.up, 1.0))
    for snap, t in zip(snaps, times):
        xs = (ex["us"] - a.up) * t
        xx = np.linspace(snap["x"].min(), snap["x"].max(), 2001)
        for ax, (k, lab, behind, ahead, f) in zip(axes, keys):
            if k not in snap:
                continue
            line, = ax.plot(snap["x"] * 1e3, snap[k] * f, ".", ms=2, label="armando t = %.3g us" % (t * 1e6))
            ahead_v = np.where(xx < 0, ahead, -ahead) if k == "vx" else np.full_like(xx, ahead)
            exact = np.where(np.abs(xx) < xs, behind, ahead_v)
            ax.plot(xx * 1e3, exact * f, "-", lw=1, color=line.get_color(), alpha=0.7)
    for ax, (k, lab, _, _, _) in zip(axes, keys):
        ax.set_xlabel("x [mm]")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    if len(a.csv) < 2 or len(a.t) != len(a.csv):
        print("compare_hugoniot: error: give two or more snapshots and one --t per snapshot", file=sys.stderr)
        return 2
    try:
        snaps = [load(f) for f in a.csv]
    except SnapshotError as exc:
        print("compare_hugoniot: error: %s" % exc, file=sys.stderr)
        return 2
    ex = exact_state(a)
    level = 0.5 * (a.rho0 + ex["rho1"])
    fronts = [(crossing(s["x"], s["rho"], level, -1), crossing(s["x"], s["rho"], level, +1)) for s in snaps]
    dt = a.t[-1] - a.t[0]
    speeds = [abs(fronts[-1][k] - fronts[0][k]) / dt for k in (0, 1)]
    us_run = a.up + 0.5 * (speeds[0] + speeds[1])
    last = snaps[-1]
    xs = 0.5 * (abs(fronts[-1][0]) + abs(fronts[-1][1]))
    ax_ = np.abs(last["x"])
    plateau = (ax_ > 0.25 * xs) & (ax_ < 0.75 * xs)
    if not np.isfinite(xs) or plateau.sum() < 3:
        rho1 = p1 = v1 = e1 = float("nan")
    else:
        rho1 = float(last["rho"][plateau].mean())
        p1 = float(last["p"][plateau].mean())
        v1 = float(np.abs(last["vx"][plateau]).mean()) if "vx" in last else float("nan")
        e1 = float(last["e"][plateau].mean()) if "e" in last else float("nan")
    m = {"us_exact": ex["us"], "us_run": us_run, "us_rel_error": abs(us_run / ex["us"] - 1.0),
         "front_speed_left": speeds[0], "front_speed_right": speeds[1],
         "rho1_exact": ex["rho1"], "rho1_run": rho1,
         "compression_error": abs(rho1 - ex["rho1"]) / (ex["rho1"] - a.rho0),
         "p1_exact": ex["p1"], "p1_run": p1, "p1_rel_error": abs(p1 / ex["p1"] - 1.0),
         "e1_exact": ex["e1"], "e1_run": e1, "mean_abs_v1": v1,
         "n_plateau": float(plateau.sum()), "n_particles": float(len(last["x"]))}
    checks = [mx.check("us_rel_error", m["us_rel_error"], a.max_us_error),
              mx.check("p1_rel_error", m["p1_rel_error"], a.max_p_error),
              mx.check("compression_error", m["compression_error"], a.max_compression_error)]
    plots = []
    if a.plot:
        plot(a.plot, snaps, a.t, ex, a, "%s: u_p %g m/s, U_s %.1f (exact %.1f), p1 %.4g GPa (exact %.4g)"
             % (a.case, a.up, us_run, ex["us"], p1 * 1e-9, ex["p1"] * 1e-9))
        plots.append(a.plot)
    params = {"rho0": a.rho0, "c0": a.c0, "s": a.s, "up": a.up, "t": a.t}
    if a.json:
        mx.write(a.json, a.case, "validation/hugoniot/compare_hugoniot.py", a.csv[-1], params, m, checks, plots)
    ok = all(c["pass"] for c in checks)
    print("compare_hugoniot: %s: U_s %.2f vs %.2f m/s (%.2e), p1 %.5g vs %.5g Pa (%.2e), "
          "rho1 %.2f vs %.2f kg/m^3 (compression error %.2e), e1 %.1f vs %.1f J/kg"
          % ("PASS" if ok else "FAIL", us_run, ex["us"], m["us_rel_error"], p1, ex["p1"], m["p1_rel_error"],
             rho1, ex["rho1"], m["compression_error"], e1, ex["e1"]))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Compare an armando 1D shock-tube snapshot with the exact Riemann solution.

Defaults are the Liu & Liu (2003) shock tube, the book's SPH test: left rho 1, p 1,
right rho 0.25, p 0.1795, u 0 on both sides, gamma 1.4, interface x0 = 0, t = 0.2
(dimensionless units).  Errors are taken over particles with xmin <= x <= xmax
(default -0.4..0.4: away from the ends of the particle column, whose free boundaries
are not part of the Riemann problem).

Exit status: 0 when mean |rho - rho_exact| <= --max-mean-rho-error, 1 when not,
2 when the input cannot be read."""
import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "riemann"))
import exact_riemann  # noqa: E402
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", help="armando CSV snapshot (1D: x, vx, rho, p, e, ...)")
    ap.add_argument("--t", type=float, default=0.2, help="time of the snapshot (default 0.2)")
    ap.add_argument("--gamma", type=float, default=1.4)
    ap.add_argument("--x0", type=float, default=0.0, help="initial interface position")
    ap.add_argument("--rho-left", type=float, default=1.0)
    ap.add_argument("--u-left", type=float, default=0.0)
    ap.add_argument("--p-left", type=float, default=1.0)
    ap.add_argument("--rho-right", type=float, default=0.25)
    ap.add_argument("--u-right", type=float, default=0.0)
    ap.add_argument("--p-right", type=float, default=0.1795)
    ap.add_argument("--xmin", type=float, default=-0.4, help="error window, lower end")
    ap.add_argument("--xmax", type=float, default=0.4, help="error window, upper end")
    ap.add_argument("--max-mean-rho-error", type=float, default=1.2e-2,
                    help="pass threshold on mean |rho - rho_exact| in the window (default 1.2e-2)")
    ap.add_argument("--plot", help="write a 4-panel PNG (rho, u, p, e)")
    ap.add_argument("--json", help="write the metrics as JSON")
    ap.add_argument("--case", default="sod", help="case name recorded in the JSON")
    return ap.parse_args(argv)


def plot(path, x, num, exact_fn, window, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    xs = np.linspace(min(x.min(), window[0]), max(x.max(), window[1]), 2001)
    ex = exact_fn(xs)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    labels = (("rho", "density"), ("u", "velocity"), ("p", "pressure"), ("e", "specific internal energy"))
    for ax, (k, lab) in zip(axes.flat, labels):
        if num.get(k) is None:
            ax.text(0.5, 0.5, "no %s column" % k, ha="center", transform=ax.transAxes)
        else:
            ax.plot(x, num[k], ".", ms=3, color="tab:blue", label="armando")
        ax.plot(xs, ex[k], "-", lw=1.2, color="k", label="exact")
        ax.axvspan(window[0], window[1], color="0.93", zorder=-1)
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(loc="best")
    for ax in axes[1]:
        ax.set_xlabel("x")
    fig.suptitle(title)
    fig.tight_layout()
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        snap = read_csv(a.csv)
        require(snap, a.csv, "x", "rho")
    except SnapshotError as exc:
        print("compare_sod: error: %s" % exc, file=sys.stderr)
        return 2
    left = (a.rho_left, a.u_left, a.p_left)
    right = (a.rho_right, a.u_right, a.p_right)

    def exact(xq):
        r, u, p, e = exact_riemann.solve(left, right, a.gamma, a.x0, a.t, xq)
        return {"rho": r, "u": u, "p": p, "e": e}

    x = snap["x"]
    order = np.argsort(x)
    x = x[order]
    num = {"rho": snap["rho"][order],
           "u": snap["vx"][order] if "vx" in snap else None,
           "p": snap["p"][order] if "p" in snap else None,
           "e": snap["e"][order] if "e" in snap else None}
    ex = exact(x)
    win = (x >= a.xmin) & (x <= a.xmax)
    if not win.any():
        print("compare_sod: error: no particle in the window [%g, %g]" % (a.xmin, a.xmax), file=sys.stderr)
        return 2
    p_star, u_star = exact_riemann.star_state(left, right, a.gamma)
    m = {"n_particles": float(len(x)), "n_window": float(win.sum()),
         "exact_p_star": p_star, "exact_u_star": u_star}
    for k in ("rho", "u", "p", "e"):
        if num[k] is None:
            m["mean_abs_%s_error" % k] = None
            m["max_abs_%s_error" % k] = None
            continue
        d = np.abs(num[k][win] - ex[k][win])
        m["mean_abs_%s_error" % k] = float(d.mean())
        m["max_abs_%s_error" % k] = float(d.max())
    checks = [mx.check("mean_abs_rho_error", m["mean_abs_rho_error"], a.max_mean_rho_error)]

    plots = []
    if a.plot:
        plot(a.plot, x, num, exact, (a.xmin, a.xmax),
             "%s: t = %g, mean |drho| = %.3g (tol %.3g)" % (a.case, a.t, m["mean_abs_rho_error"],
                                                          a.max_mean_rho_error))
        plots.append(a.plot)
    params = {"t": a.t, "gamma": a.gamma, "x0": a.x0, "left": left, "right": right,
              "window": [a.xmin, a.xmax]}
    if a.json:
        mx.write(a.json, a.case, "validation/sod/compare_sod.py", a.csv, params, m, checks, plots)

    for k in ("rho", "u", "p", "e"):
        if m["mean_abs_%s_error" % k] is not None:
            print("%-4s mean |err| %.4e  max |err| %.4e" % (k, m["mean_abs_%s_error" % k], m["max_abs_%s_error" % k]))
    if checks[0]["pass"]:
        print("compare_sod: PASS: mean |rho - rho_exact| = %.4e <= %.4e over %d particles"
              % (m["mean_abs_rho_error"], a.max_mean_rho_error, win.sum()))
        return 0
    print("compare_sod: FAIL: mean |rho - rho_exact| = %.4e > %.4e over %d particles in [%g, %g]"
          % (m["mean_abs_rho_error"], a.max_mean_rho_error, win.sum(), a.xmin, a.xmax))
    return 1


if __name__ == "__main__":
    sys.exit(main())

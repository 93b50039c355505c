#!/usr/bin/python3
"""Patch test: a pressure-free cloud in free fall against x = x0 + g t^2/2, v = g t.

The initial snapshot (step 0) gives the lattice; the final one must be that lattice moved
by g t^2/2 (the leap-frog is exact for a constant acceleration) with every velocity equal
to g (t - dt/2): armando's leap-frog stores v at the half step before the snapshot.
No particle ids are needed: both sets are sorted by (x, y[, z]), an order that a uniform
translation keeps.

Metrics: max |x - x_exact| / |g t^2/2| and max |v - v_exact| / |g t| over all particles.
Exit status: 0 when both are within --max-rel-error, 1 when not, 2 on bad input."""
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
    ap.add_argument("initial", help="CSV snapshot at t = 0")
    ap.add_argument("final", help="CSV snapshot at t")
    ap.add_argument("--t", type=float, required=True, help="time of the final snapshot (s)")
    ap.add_argument("--dt", type=float, required=True, help="time step (the stored v lags by dt/2)")
    ap.add_argument("--g", type=float, nargs="+", default=[0.0, -9.81], help="acceleration vector (default 0 -9.81)")
    ap.add_argument("--max-rel-error", type=float, default=1e-10,
                    help="tolerance on both relative errors (default 1e-10: round-off of the sums)")
    mx.add_output_args(ap, "free_fall", "write a PNG (initial and final cloud, error histogram)")
    return ap.parse_args(argv)


def load(path, dim):
    snap = read_csv(path)
    axes = ("x", "y", "z")[:dim]
    vels = ("vx", "vy", "vz")[:dim]
    require(snap, path, *(axes + vels))
    x = np.column_stack([snap[k] for k in axes])
    v = np.column_stack([snap[k] for k in vels])
    order = np.lexsort(x.T[::-1])                 # sort by x, then y, then z
    return x[order], v[order]


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    g = np.asarray(a.g, dtype=float)
    dim = len(g)
    try:
        x0, v0 = load(a.initial, dim)
        x1, v1 = load(a.final, dim)
    except SnapshotError as exc:
        print("compare_free_fall: error: %s" % exc, file=sys.stderr)
        return 2
    if len(x0) != len(x1):
        print("compare_free_fall: error: %d particles at t = 0, %d at t" % (len(x0), len(x1)), file=sys.stderr)
        return 2
    shift = 0.5 * g * a.t ** 2
    gn = float(np.linalg.norm(g))
    x_exact = x0 + shift                          # sorted order is kept by a translation
    v_exact = v0 + g * (a.t - 0.5 * a.dt)
    ex = float(np.max(np.linalg.norm(x1 - x_exact, axis=1))) / (0.5 * gn * a.t ** 2)
    ev = float(np.max(np.linalg.norm(v1 - v_exact, axis=1))) / (gn * a.t)
    cm = float(np.linalg.norm(x1.mean(axis=0) - x0.mean(axis=0) - shift)) / (0.5 * gn * a.t ** 2)
    m = {"n_particles": float(len(x1)), "fall_exact": 0.5 * gn * a.t ** 2,
         "max_rel_position_error": ex, "max_rel_velocity_error": ev, "centroid_rel_error": cm}
    checks = [mx.check("max_rel_position_error", ex, a.max_rel_error),
              mx.check("max_rel_velocity_error", ev, a.max_rel_error)]
    plots = []
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
        ax[0].plot(x0[:, 0], x0[:, -1], ".", ms=2, label="t = 0")
        ax[0].plot(x1[:, 0], x1[:, -1], ".", ms=2, label="t = %g s" % a.t)
        ax[0].plot(x_exact[:, 0], x_exact[:, -1], "k+", ms=3, alpha=0.4, label="x0 + g t$^2$/2")
        ax[0].set_aspect("equal", adjustable="datalim")
        ax[0].legend(loc="best", fontsize=8)
        ax[0].set_xlabel("x [m]")
        ax[0].set_ylabel("height [m]")
        err = np.linalg.norm(x1 - x_exact, axis=1) / (0.5 * gn * a.t ** 2)
        ax[1].hist(np.log10(np.maximum(err, 1e-17)), bins=30)
        ax[1].axvline(np.log10(a.max_rel_error), color="r", ls="--", label="tolerance")
        ax[1].set_xlabel("log10 |x - x_exact| / (g t$^2$/2)")
        ax[1].set_ylabel("particles")
        ax[1].legend(loc="best")
        fig.suptitle("%s: max position error %.2g, velocity error %.2g (relative; tol %.2g)"
                     % (a.case, ex, ev, a.max_rel_error))
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig.savefig(a.plot, dpi=100)
        plt.close(fig)
        plots.append(a.plot)
    params = {"t": a.t, "dt": a.dt, "g": list(g)}
    if a.json:
        mx.write(a.json, a.case, "validation/free_fall/compare_free_fall.py", a.final, params, m, checks, plots)
    ok = all(c["pass"] for c in checks)
    print("compare_free_fall: %s: max relative position error %.3e, velocity error %.3e (tol %.1e), %d particles"
          % ("PASS" if ok else "FAIL", ex, ev, a.max_rel_error, len(x1)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

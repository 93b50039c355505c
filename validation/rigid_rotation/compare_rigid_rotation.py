#!/usr/bin/python3
"""Patch test: a pressure-free disc in rigid rotation must keep every velocity.

No force acts on a rigid rotation of a pressure-free medium (no strain; pairs recede), so
each particle coasts on its tangent with its initial velocity omega z x r0: at time t,
v = omega z x (x - v t) exactly (no particle ids needed), and the angular momentum
L = sum m (x v_y - y v_x) keeps its initial value (coasting keeps r x v).

Metrics: max |v - omega z x (x - v t)| / (omega R) and |L(t) - L(0)| / |L(0)|.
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
    ap.add_argument("--t", type=float, required=True, help="time of the final snapshot")
    ap.add_argument("--omega", type=float, required=True, help="angular velocity (rad/s) about z through the origin")
    ap.add_argument("--max-rel-error", type=float, default=1e-10,
                    help="tolerance on both relative errors (default 1e-10: round-off)")
    mx.add_output_args(ap, "rigid_rotation", "write a PNG (the disc coloured by the velocity error)")
    return ap.parse_args(argv)


def load(path):
    snap = read_csv(path)
    require(snap, path, "x", "y", "vx", "vy", "m")
    return snap["x"], snap["y"], snap["vx"], snap["vy"], snap["m"]


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        x0, y0, vx0, vy0, m0 = load(a.initial)
        x, y, vx, vy, m = load(a.final)
    except SnapshotError as exc:
        print("compare_rigid_rotation: error: %s" % exc, file=sys.stderr)
        return 2
    radius = float(np.max(np.hypot(x0, y0)))
    L0 = float(np.sum(m0 * (x0 * vy0 - y0 * vx0)))
    L = float(np.sum(m * (x * vy - y * vx)))
    xs, ys = x - vx * a.t, y - vy * a.t                  # where each particle started
    err = np.hypot(vx + a.omega * ys, vy - a.omega * xs) / (a.omega * radius)
    start_err = float(np.max(np.hypot(vx0 + a.omega * y0, vy0 - a.omega * x0))) / (a.omega * radius)
    m_ = {"n_particles": float(len(x)), "radius": radius, "L0": L0, "L": L,
          "max_rel_velocity_error": float(err.max()), "rel_angular_momentum_change": abs(L - L0) / abs(L0),
          "initial_field_error": start_err}
    checks = [mx.check("max_rel_velocity_error", m_["max_rel_velocity_error"], a.max_rel_error),
              mx.check("rel_angular_momentum_change", m_["rel_angular_momentum_change"], a.max_rel_error)]
    if start_err > a.max_rel_error:                       # the input is not a rigid rotation at all
        print("compare_rigid_rotation: error: the initial snapshot is not omega z x r (%.3g)" % start_err,
              file=sys.stderr)
        return 2
    plots = []
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10.5, 4.6))
        ax[0].quiver(x0, y0, vx0, vy0, color="0.6", scale=30, width=0.002, label="t = 0")
        ax[0].quiver(x, y, vx, vy, color="tab:blue", scale=30, width=0.002, label="t = %g s" % a.t)
        ax[0].set_aspect("equal")
        ax[0].legend(loc="upper right", fontsize=8)
        ax[0].set_xlabel("x [m]")
        ax[0].set_ylabel("y [m]")
        sc = ax[1].scatter(xs, ys, c=np.log10(np.maximum(err, 1e-17)), s=6, cmap="viridis")
        fig.colorbar(sc, ax=ax[1], label=r"log10 |v - $\omega$ z x r$_0$| / ($\omega$ R)")
        ax[1].set_aspect("equal")
        ax[1].set_xlabel("x0 [m]")
        ax[1].set_ylabel("y0 [m]")
        fig.suptitle("%s: max velocity error %.2g, |dL/L| %.2g (tol %.2g)"
                     % (a.case, m_["max_rel_velocity_error"], m_["rel_angular_momentum_change"], a.max_rel_error))
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig.savefig(a.plot, dpi=100)
        plt.close(fig)
        plots.append(a.plot)
    params = {"t": a.t, "omega": a.omega}
    if a.json:
        mx.write(a.json, a.case, "validation/rigid_rotation/compare_rigid_rotation.py", a.final, params, m_,
                 checks, plots)
    ok = all(c["pass"] for c in checks)
    print("compare_rigid_rotation: %s: max velocity error %.3e of omega R, |dL/L| %.3e (tol %.1e), %d particles"
          % ("PASS" if ok else "FAIL", m_["max_rel_velocity_error"], m_["rel_angular_momentum_change"],
             a.max_rel_error, len(x)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

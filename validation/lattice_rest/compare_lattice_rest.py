#!/usr/bin/python3
"""Patch test: a uniform lattice at rest must stay at rest.

Compares the final snapshot with the initial one: particles are matched by their lattice
index round((x - corner)/dx) (no ids needed; at rest they move far less than dx).  Metrics: max |v|/c0,
max |rho(t) - rho(0)|/rho(0), max |e(t) - e(0)|/e(0) (when e(0) > 0) and max displacement
/ dx.  On a uniform state every SPH pair force cancels by symmetry, so all of these are
round-off unless a term or a wall breaks the symmetry.

Exit status: 0 when every metric is within --max-rel-error, 1 when not, 2 on bad input."""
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
    ap.add_argument("final", help="CSV snapshot at the end")
    ap.add_argument("--dx", type=float, required=True, help="lattice spacing")
    ap.add_argument("--c0", type=float, required=True, help="sound speed (velocity scale)")
    ap.add_argument("--max-rel-error", type=float, default=1e-10,
                    help="tolerance on each metric (default 1e-10: round-off of the pair sums)")
    mx.add_output_args(ap, "lattice_rest", "write a PNG (|v| and density change over the lattice)")
    return ap.parse_args(argv)


def load(path, dx, origin=None):
    snap = read_csv(path)
    axes = [k for k in ("x", "y", "z") if k in snap]
    require(snap, path, "rho", *axes)
    x = np.column_stack([snap[k] for k in axes])
    v = np.column_stack([snap.get("v" + k, np.zeros(len(x))) for k in axes])
    origin = x.min(axis=0) if origin is None else origin     # lattice index from the initial corner
    key = np.round((x - origin) / dx).astype(np.int64)
    order = np.lexsort(key.T[::-1])
    e = snap.get("e", np.zeros(len(x)))
    return x[order], v[order], snap["rho"][order], e[order], key[order], origin


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        x0, v0, r0, e0, k0, origin = load(a.initial, a.dx)
        x1, v1, r1, e1, k1, _ = load(a.final, a.dx, origin)
    except SnapshotError as exc:
        print("compare_lattice_rest: error: %s" % exc, file=sys.stderr)
        return 2
    if len(x0) != len(x1):
        print("compare_lattice_rest: error: %d particles at t = 0, %d at the end" % (len(x0), len(x1)), file=sys.stderr)
        return 2
    moved = int(np.any(k0 != k1, axis=1).sum())     # left its lattice cell: counted, matched by index
    m = {"n_particles": float(len(x1)), "particles_off_lattice": float(moved),
         "max_speed_over_c0": float(np.max(np.linalg.norm(v1, axis=1))) / a.c0,
         "max_density_change": float(np.max(np.abs(r1 - r0) / r0)),
         "max_displacement_over_dx": float(np.max(np.linalg.norm(x1 - x0, axis=1))) / a.dx if not moved else float("inf")}
    hot = e0 > 0
    m["max_energy_change"] = float(np.max(np.abs(e1[hot] - e0[hot]) / e0[hot])) if hot.any() else 0.0
    checks = [mx.check(k, m[k], a.max_rel_error) for k in
              ("max_speed_over_c0", "max_density_change", "max_energy_change", "max_displacement_over_dx")]
    plots = []
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.3))
        two = x1.shape[1] >= 2
        yy = x1[:, 1] if two else np.zeros(len(x1))
        for axi, val, lab in ((ax[0], np.linalg.norm(v1, axis=1) / a.c0, "|v| / c0"),
                              (ax[1], np.abs(r1 - r0) / r0, "|rho(t) - rho(0)| / rho(0)")):
            sc = axi.scatter(x1[:, 0], yy, c=np.log10(np.maximum(val, 1e-18)), s=8, cmap="viridis")
            fig.colorbar(sc, ax=axi, label="log10 " + lab)
            axi.set_aspect("equal", adjustable="datalim")
            axi.set_xlabel("x")
            axi.set_ylabel("y")
        fig.suptitle("%s: max |v|/c0 %.2g, max density change %.2g (tol %.2g)"
                     % (a.case, m["max_speed_over_c0"], m["max_density_change"], a.max_rel_error))
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig.savefig(a.plot, dpi=100)
        plt.close(fig)
        plots.append(a.plot)
    params = {"dx": a.dx, "c0": a.c0}
    if a.json:
        mx.write(a.json, a.case, "validation/lattice_rest/compare_lattice_rest.py", a.final, params, m, checks, plots)
    ok = all(c["pass"] for c in checks)
    print("compare_lattice_rest: %s: max |v|/c0 %.3e, density change %.3e, energy change %.3e, "
          "displacement/dx %.3e (tol %.1e), %d particles"
          % ("PASS" if ok else "FAIL", m["max_speed_over_c0"], m["max_density_change"], m["max_energy_change"],
             m["max_displacement_over_dx"], a.max_rel_error, len(x1)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Compare the time-averaged pressure of a settled hydrostatic column with rho0 g (H - y).

A column started at uniform density drops, and then rings at its acoustic period 4H/c0
for a long time (weakly damped); its mean state is hydrostatic.  So the comparison is of
the time average over the given snapshots (give several per period over a few periods):
in each snapshot the particles are grouped into horizontal layers of one spacing counted
down from the top, each layer's mean pressure and height is taken, and those are averaged
over the snapshots.  The free surface H is half a spacing above the mean top layer (the
column is compressed by ~rho0 g H^2/(2 K), which a nominal H would count as a pressure
error).  Interior: layers more than --surface-layers spacings below the surface (the free
surface's kernel-deficient neighbourhood is not part of the hydrostatic check).

Metrics (interior layers): rms of (p - p_hyd)/(rho0 g H), and max |p - p_hyd|/p_hyd
relative to the local hydrostatic pressure (as tests/integration/ghost_walls_test.cpp).
Inputs: CSV files, or folders whose *.csv snapshots are used (--last N keeps the last N in
sorted order).  Exit status: 0 when both are within tolerance, 1 when not, 2 on bad input."""
import argparse
import glob
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import metrics as mx  # noqa: E402
from common.snapshot import SnapshotError, read_csv, require  # noqa: E402


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("inputs", nargs="+", help="CSV snapshots of the settled column, or folders of them")
    ap.add_argument("--last", type=int, help="use only the last N snapshots (sorted by name)")
    ap.add_argument("--rho0", type=float, default=1000.0, help="reference density (kg/m^3)")
    ap.add_argument("--g", type=float, default=9.81, help="gravity magnitude (m/s^2), along -y (2D) or -z (3D)")
    ap.add_argument("--dx", type=float, required=True, help="particle spacing (m)")
    ap.add_argument("--surface-layers", type=float, default=2.5,
                    help="interior: deeper than this many spacings below the surface (default 2.5)")
    ap.add_argument("--max-rms-error", type=float, default=0.01,
                    help="tolerance on rms (p - p_hyd)/(rho0 g H) (default 0.01)")
    ap.add_argument("--max-rel-error", type=float, default=0.02,
                    help="tolerance on max |p - p_hyd|/p_hyd in the interior (default 0.02)")
    mx.add_output_args(ap, "hydrostatic_tank", "write a PNG (p against depth)")
    return ap.parse_args(argv)


def snapshot_files(inputs, last):
    files = []
    for item in inputs:
        files += sorted(glob.glob(os.path.join(item, "*.csv"))) if os.path.isdir(item) else [item]
    return files[-last:] if last else files


def layers(path, dx):
    """Per layer (0 = top): mean height and mean pressure; also all (y, p) for the plot."""
    snap = read_csv(path)
    up = "z" if "z" in snap else "y"
    require(snap, path, up, "p")
    y, p = snap[up], snap["p"]
    k = np.floor((y.max() + 0.5 * dx - y) / dx).astype(int)
    n = k.max() + 1
    cnt = np.bincount(k, minlength=n)
    return (np.bincount(k, weights=y, minlength=n) / np.maximum(cnt, 1),
            np.bincount(k, weights=p, minlength=n) / np.maximum(cnt, 1), cnt, y, p)


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    files = snapshot_files(a.inputs, a.last)
    try:
        if not files:
            raise SnapshotError("no snapshot among %s" % " ".join(a.inputs))
        per = [layers(f, a.dx) for f in files]
    except SnapshotError as exc:
        print("compare_hydrostatic: error: %s" % exc, file=sys.stderr)
        return 2
    n = min(len(s[0]) for s in per)
    if any(np.any(s[2][:n] == 0) for s in per):
        print("compare_hydrostatic: error: a layer is empty in some snapshot (not a settled column?)",
              file=sys.stderr)
        return 2
    y = np.mean([s[0][:n] for s in per], axis=0)
    p = np.mean([s[1][:n] for s in per], axis=0)
    surface = float(y[0] + 0.5 * a.dx)
    depth = surface - y
    p_hyd = a.rho0 * a.g * depth
    inner = depth > a.surface_layers * a.dx
    if inner.sum() < 3:
        print("compare_hydrostatic: error: fewer than 3 layers below the surface layers", file=sys.stderr)
        return 2
    scale = a.rho0 * a.g * surface
    rms = float(np.sqrt(np.mean(((p[inner] - p_hyd[inner]) / scale) ** 2)))
    rel = float(np.max(np.abs(p[inner] - p_hyd[inner]) / p_hyd[inner]))
    # how much the column still rings: the spread of the floor layer's pressure over the snapshots
    floor = np.array([s[1][n - 1] for s in per])
    m = {"snapshots": float(len(per)), "layers": float(n), "interior_layers": float(inner.sum()),
         "surface": surface, "rms_pressure_error": rms, "max_rel_pressure_error": rel,
         "floor_pressure_ringing": float((floor.max() - floor.min()) / (2 * scale))}
    checks = [mx.check("rms_pressure_error", rms, a.max_rms_error),
              mx.check("max_rel_pressure_error", rel, a.max_rel_error)]
    plots = []
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4.5))
        last = per[-1]
        ax[0].plot(last[4] / 1e3, surface - last[3], ".", ms=2, color="0.6", label="particles, last snapshot")
        ax[0].plot(p / 1e3, depth, "o", ms=4, label="layer means, time-averaged")
        dd = np.linspace(0, depth.max(), 50)
        ax[0].plot(a.rho0 * a.g * dd / 1e3, dd, "k-", lw=1.2, label=r"$\rho_0 g (H - y)$")
        ax[0].invert_yaxis()
        ax[0].set_xlabel("p [kPa]")
        ax[0].set_ylabel("depth H - y [m]")
        ax[0].legend(loc="best", fontsize=8)
        ax[0].grid(alpha=0.3)
        ax[1].plot((p - p_hyd) / scale, depth, "o-", ms=4, color="tab:red")
        ax[1].axhline(a.surface_layers * a.dx, color="0.5", ls=":", label="interior below")
        ax[1].invert_yaxis()
        ax[1].set_xlabel(r"$(\bar p - \rho_0 g (H - y)) / (\rho_0 g H)$")
        ax[1].set_ylabel("depth [m]")
        ax[1].legend(loc="best")
        ax[1].grid(alpha=0.3)
        fig.suptitle("%s: %d snapshots; rms %.2g of rho g H (tol %.2g), max %.2g of rho g (H-y) (tol %.2g)"
                     % (a.case, len(per), rms, a.max_rms_error, rel, a.max_rel_error))
        fig.tight_layout()
        os.makedirs(os.path.dirname(os.path.abspath(a.plot)), exist_ok=True)
        fig.savefig(a.plot, dpi=100)
        plt.close(fig)
        plots.append(a.plot)
    params = {"rho0": a.rho0, "g": a.g, "dx": a.dx, "surface_layers": a.surface_layers,
              "first": os.path.basename(files[0]), "last": os.path.basename(files[-1])}
    if a.json:
        mx.write(a.json, a.case, "validation/hydrostatic/compare_hydrostatic.py", files[-1], params, m,
                 checks, plots)
    ok = all(c["pass"] for c in checks)
    print("compare_hydrostatic: %s: surface %.5f m, rms %.3e (tol %.3g), max rel %.3e (tol %.3g); "
          "%d snapshots, floor ringing +-%.2g of rho g H"
          % ("PASS" if ok else "FAIL", surface, rms, a.max_rms_error, rel, a.max_rel_error, len(per),
             m["floor_pressure_ringing"]))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())

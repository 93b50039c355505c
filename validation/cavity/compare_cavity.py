#!/usr/bin/env python3
"""Shear-driven cavity: centre-line velocity profiles of an armando CSV snapshot against
Ghia, Ghia & Shin (1982) (ghia_1982_re100.csv beside this script).

At each published point the SPH velocity is the mean velocity of the fluid particles within
1.5 dx of it; the error is |SPH - Ghia| / U. Points on the
walls (coordinate 0 or 1) are skipped. Exit 1 when the largest error exceeds --tol.

  /usr/bin/python3 validation/cavity/compare_cavity.py OUT/cavity_re100_2d_LAST.csv \
      --U 1 --L 1 --dx 0.025 --tol 0.05 --png cavity.png --json cavity.json
"""
import argparse
import csv
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
from common import metrics as mx  # noqa: E402


def read_ghia(path):
    rows = {"u": [], "v": []}
    with open(path) as fh:
        for row in csv.reader(l for l in fh if not l.startswith("#")):
            if row[0] == "line":
                continue
            rows[row[0]].append((float(row[1]), float(row[2])))
    return rows


def read_snapshot(path):
    pts = []
    with open(path) as fh:
        r = csv.reader(fh)
        head = next(r)
        ix, iy = head.index("x"), head.index("y")
        iu, iv = head.index("vx"), head.index("vy")
        ik = head.index("kind") if "kind" in head else None
        for row in r:
            if ik is not None and int(float(row[ik])) != 0:
                continue
            pts.append((float(row[ix]), float(row[iy]), float(row[iu]), float(row[iv])))
    return pts


def average(pts, x, y, radius, comp):
    s, n = 0.0, 0
    for p in pts:
        if math.hypot(p[0] - x, p[1] - y) <= radius:
            s += p[comp]
            n += 1
    return s / n if n else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("snapshot")
    ap.add_argument("--U", type=float, default=1.0)
    ap.add_argument("--L", type=float, default=1.0)
    ap.add_argument("--dx", type=float, default=0.025)
    ap.add_argument("--tol", type=float, default=0.05, help="largest |error| / U")
    ap.add_argument("--ghia", default=os.path.join(HERE, "ghia_1982_re100.csv"))
    ap.add_argument("--png", "--plot", dest="png")
    ap.add_argument("--json", help="metrics in the layout of validation/common/metrics.py")
    ap.add_argument("--case", default="cavity_re100")
    a = ap.parse_args()
    ghia = read_ghia(a.ghia)
    pts = read_snapshot(a.snapshot)
    rad = 1.5 * a.dx
    out = {"u": [], "v": []}
    worst = 0.0
    for line, comp in (("u", 2), ("v", 3)):
        for c, ref in ghia[line]:
            if c <= 0.0 or c >= 1.0:
                continue
            x, y = (0.5 * a.L, c * a.L) if line == "u" else (c * a.L, 0.5 * a.L)
            sph = average(pts, x, y, rad, comp) / a.U
            err = abs(sph - ref)
            worst = max(worst, err)
            out[line].append({"coord": c, "ghia": ref, "sph": sph, "error": err})
            print(f"{line} at {c:.4f}: SPH {sph:+.4f}  Ghia {ref:+.4f}  |error| {err:.4f} U")
    print(f"largest error {worst:.4f} U (tolerance {a.tol} U)")
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(9, 4))
        for k, (line, lab) in enumerate((("u", "u/U at x = L/2 against y/L"),
                                         ("v", "v/U at y = L/2 against x/L"))):
            c = [p["coord"] for p in out[line]]
            ax[k].plot(c, [p["ghia"] for p in out[line]], "ko", label="Ghia et al. 1982")
            ax[k].plot(c, [p["sph"] for p in out[line]], "r.-", label="armando (ghost walls)")
            ax[k].set_title(lab)
            ax[k].grid(alpha=0.3)
            ax[k].legend()
        fig.tight_layout()
        fig.savefig(a.png, dpi=100)
    if a.json:
        metrics = {"max_abs_velocity_error": worst}
        for line in ("u", "v"):
            errs = [p["error"] for p in out[line] if math.isfinite(p["error"])]
            metrics["max_abs_%s_error" % line] = max(errs) if errs else math.nan
            metrics["mean_abs_%s_error" % line] = sum(errs) / len(errs) if errs else math.nan
        worst_all = worst if all(math.isfinite(p["error"]) for l in out.values() for p in l) else math.nan
        mx.write(a.json, a.case, os.path.abspath(__file__), a.snapshot,
                 {"U": a.U, "L": a.L, "dx": a.dx, "tol": a.tol}, metrics,
                 [mx.check("max_abs_velocity_error", worst_all, a.tol)], [a.png] if a.png else [])
    return 0 if worst <= a.tol else 1


if __name__ == "__main__":
    sys.exit(main())

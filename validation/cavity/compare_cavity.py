#!/usr/bin/env python3
"""Shear-driven cavity: centre-line velocity profiles of an armando CSV snapshot against
Ghia, Ghia & Shin (1982) (ghia_1982_re100.csv beside this script).

At each published point the SPH velocity is the value there of the least-squares plane
u = a + b (x - x0) + c (y - y0) through the fluid particles within 1.5 dx of it (their mean
where fewer than three are found). A plain mean of a disc that the lid or a wall cuts is
biased where the profile is steep: at Ghia's point y = 0.9766 L the disc lies mostly below
the point: on Ghia's own profile, sampled at dx = L/40, the mean is up to 0.073 U off (at
y = 0.9531 L), the plane 0.017 U (the kinks of the piecewise-linear sampled profile;
validation/selftest/test_compare_scripts.py). The plane is exact for a linear profile. The error is |SPH - Ghia| / U. Points on the walls
(coordinate 0 or 1) are skipped. Exit 1 when the largest error exceeds --tol.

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


def local_fit(pts, x, y, radius, comp):
    """Value at (x, y) of the least-squares plane through the particles within radius."""
    near = [p for p in pts if math.hypot(p[0] - x, p[1] - y) <= radius]
    if not near:
        return float("nan")
    mean = sum(p[comp] for p in near) / len(near)
    if len(near) < 3:
        return mean
    # Normal equations of u = a + b dx + c dy, solved by Cramer's rule (3 x 3).
    s = [[0.0] * 3 for _ in range(3)]
    r = [0.0] * 3
    for p in near:
        f = (1.0, p[0] - x, p[1] - y)
        for i in range(3):
            r[i] += f[i] * p[comp]
            for j in range(3):
                s[i][j] += f[i] * f[j]

    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(s)
    if abs(d) < 1e-12 * radius ** 4 * len(near) ** 3:  # collinear: no plane
        return mean
    m0 = [[r[i], s[i][1], s[i][2]] for i in range(3)]
    return det(m0) / d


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
            sph = local_fit(pts, x, y, rad, comp) / a.U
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

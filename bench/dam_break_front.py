#!/usr/bin/env python3
"""Water front of the 3D dam break (bench/dam_break_3d.yaml) from its CSV snapshots.

Front = largest x of the fluid particles (kind 0) in each snapshot, measured from the wall
at x = 0, in units of the column length L = 0.4 m, against T = t sqrt(2 g / L) (Martin &
Moyce 1952; Koshizuka & Oka 1996), and the fluid particles outside the tank interior or
inside the obstacle (through a wall layer: should stay 0). Plotted beside Ritter's
shallow-water front x = L + 2 sqrt(g H) t, the upper bound for an ideal fluid, and Martin &
Moyce's measured fronts for a column twice as high as wide (n^2 = 2; values as read from their Fig. / as
tabulated in SPH validation papers -- approximate, and for another aspect ratio than the
0.3 m x 0.4 m column here). The front hits the obstacle at x = 0.9 m (x/L = 2.25).

  python3 bench/dam_break_front.py OUTDIR [OUTDIR2 ...] --labels "dp 8.5 mm" --png bench/figures/dam_break_front.png
"""
import argparse
import csv
import glob
import math
import os
import re

L, H, G = 0.4, 0.3, 9.81
# Martin & Moyce (1952), n^2 = 2: (T, Z = x / a).
MARTIN_MOYCE = [(0.41, 1.11), (0.84, 1.22), (1.19, 1.44), (1.43, 1.67), (1.63, 1.89), (1.83, 2.11),
                (1.98, 2.33), (2.20, 2.56), (2.32, 2.78), (2.51, 3.00), (2.65, 3.22), (2.81, 3.44),
                (2.97, 3.67), (3.11, 3.89)]




# Tank interior and obstacle (m): a fluid particle outside the one or inside the other has
# gone through a wall layer.
TANK = ((0.0, 1.598), (0.0, 0.6715), (0.0, 10.0))
OBSTACLE = ((0.901, 1.02), (0.238, 0.357), (0.0, 0.4505))


def front(outdir, dt):
    """(t, x_front, fluid particles that went through a wall) per snapshot."""
    rows = []
    for f in sorted(glob.glob(os.path.join(outdir, "*_[0-9][0-9][0-9][0-9][0-9][0-9].csv"))):
        step = int(re.search(r"_(\d{6})\.csv$", f).group(1))
        xmax, escaped = -1e9, 0
        with open(f) as fh:
            r = csv.reader(fh)
            head = next(r)
            ix, iy, iz, ik = head.index("x"), head.index("y"), head.index("z"), head.index("kind")
            for row in r:
                if int(float(row[ik])) != 0:
                    continue
                p = (float(row[ix]), float(row[iy]), float(row[iz]))
                xmax = max(xmax, p[0])
                outside = any(not (lo <= c <= hi) for c, (lo, hi) in zip(p, TANK))
                inside = all(lo < c < hi for c, (lo, hi) in zip(p, OBSTACLE))
                escaped += int(outside or inside)
        rows.append((step * dt, xmax, escaped))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("outdirs", nargs="+")
    ap.add_argument("--dt", type=float, nargs="+", required=True, help="time step of each run [s]")
    ap.add_argument("--labels", nargs="+")
    ap.add_argument("--png", default="bench/figures/dam_break_front.png")
    a = ap.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    tscale = math.sqrt(2 * G / L)
    for k, d in enumerate(a.outdirs):
        rows = front(d, a.dt[k] if k < len(a.dt) else a.dt[-1])
        lab = a.labels[k] if a.labels and k < len(a.labels) else d
        print(f"# {lab}\n# t [s]  x_front [m]  T  Z  through-wall")
        for t, x, esc in rows:
            print(f"{t:.3f} {x:.4f} {t * tscale:.3f} {x / L:.3f} {esc}")
        ax.plot([t * tscale for t, _, _ in rows], [x / L for _, x, _ in rows], "o-", ms=3,
                label=f"armando, {lab}")
    T = [0.1 * i for i in range(0, 60)]
    ax.plot(T, [1 + math.sqrt(2 * H / L) * t for t in T], "k--", lw=1, label="Ritter (shallow water), H/L = 0.75")
    ax.plot(*zip(*MARTIN_MOYCE), "ks", mfc="none", label="Martin & Moyce 1952, n$^2$ = 2 (approx.)")
    ax.axhline(0.9 / L, color="grey", lw=0.8, ls=":")
    ax.text(0.1, 0.9 / L + 0.05, "obstacle face x = 0.9 m", color="grey", fontsize=8)
    ax.set_xlabel(r"$T = t\,\sqrt{2g/L}$")
    ax.set_ylabel(r"$Z = x_{front}/L$")
    ax.set_xlim(0, 5.2)
    ax.set_ylim(0.9, 4.2)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("3D dam break (L = 0.4 m, H = 0.3 m): surge front")
    fig.tight_layout()
    os.makedirs(os.path.dirname(a.png) or ".", exist_ok=True)
    fig.savefig(a.png, dpi=120)
    print(f"wrote {a.png}")


if __name__ == "__main__":
    main()

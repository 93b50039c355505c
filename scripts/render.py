#!/usr/bin/python3
"""Render one field of an armando snapshot to a PNG, without a display.

    /usr/bin/python3 scripts/render.py out/dam/dam_break_000400.h5 --field p -o dam.png
    /usr/bin/python3 scripts/render.py out/jet/jet_000100.h5 --field temperature --axes x,z

Particles are drawn as dots coloured by the field (matplotlib's Agg backend, so it runs
headless: no X server, no EGL). A 3D snapshot is projected on two axes (default x,z for 3D,
x,y for 2D); --slice keeps only particles within a distance of the plane through the middle
of the third axis. Reads every format armando.snapshots reads (hdf5 snapshots, particle
files, checkpoints, CSV snapshots). Exit codes: 0 ok, 2 bad input.
"""
import argparse
import os
import sys

# The source tree's package (scripts/../python), or an installation's (bin/../lib/...).
_HERE = os.path.dirname(os.path.abspath(__file__))
for _p in (os.path.join(_HERE, "..", "python"),
           os.path.join(_HERE, "..", "lib", "python3", "site-packages")):
    if os.path.isdir(os.path.join(_p, "armando")):
        sys.path.insert(0, _p)
        break

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from armando import snapshots  # noqa: E402


def fail(msg):
    sys.stderr.write("render: error: %s\n" % msg)
    sys.exit(2)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("snapshot")
    ap.add_argument("--field", default="rho", help="field to colour by (default rho)")
    ap.add_argument("--step", type=int, help="snapshot step in a multi-snapshot file")
    ap.add_argument("--axes", help="two axes of the picture, e.g. x,z")
    ap.add_argument("--slice", type=float, help="3D: keep |third axis - middle| <= SLICE [m]")
    ap.add_argument("--size", default="6,4", help="picture size in inches W,H (default 6,4)")
    ap.add_argument("--dpi", type=int, default=100)
    ap.add_argument("--title", help="title (default: file, field, time)")
    ap.add_argument("-o", "--output", required=True, help="PNG file to write")
    a = ap.parse_args(argv)
    try:
        s = snapshots.load(a.snapshot, a.step)
    except snapshots.SnapshotError as exc:
        fail(str(exc))
    if a.field not in s:
        fail("field '%s' is not in %s; fields: %s" % (a.field, a.snapshot, ", ".join(s.names())))
    names = "xyz"[: s.dim]
    axes = (a.axes or ("x,z" if s.dim == 3 else "x,y" if s.dim == 2 else "x")).split(",")
    if any(ax not in names for ax in axes) or not 1 <= len(axes) <= 2:
        fail("--axes must name one or two of %s, got '%s'" % (", ".join(names), a.axes))
    pos = np.asarray(s["position"]).reshape(len(s), -1)
    value = np.asarray(s[a.field], dtype=float)
    if value.ndim == 2:  # a vector field: its magnitude
        value = np.linalg.norm(value, axis=1)
    keep = np.ones(len(s), dtype=bool)
    if a.slice is not None and s.dim == 3:
        third = [k for k in range(3) if names[k] not in axes][0]
        mid = 0.5 * (pos[:, third].min() + pos[:, third].max())
        keep = np.abs(pos[:, third] - mid) <= a.slice
        if not keep.any():
            fail("no particle within --slice %g of the middle %s = %g; widen the slice"
                 % (a.slice, names[third], mid))
    try:
        w, h = (float(v) for v in a.size.split(","))
    except ValueError:
        fail("--size needs W,H in inches, got '%s'" % a.size)
    fig, ax = plt.subplots(figsize=(w, h), dpi=a.dpi)
    u = pos[keep, names.index(axes[0])]
    v = pos[keep, names.index(axes[1])] if len(axes) == 2 else value[keep]
    dot = max(0.5, min(20.0, 2e4 / max(1, keep.sum())))
    sc = ax.scatter(u, v, c=value[keep], s=dot, cmap="viridis", linewidths=0)
    unit = s.units.get(a.field, "")
    fig.colorbar(sc, ax=ax, label=a.field + (" [%s]" % unit if unit else ""))
    ax.set_xlabel(axes[0] + " [m]")
    ax.set_ylabel(axes[1] + " [m]" if len(axes) == 2 else a.field)
    if len(axes) == 2:
        ax.set_aspect("equal")
    t = "" if np.isnan(s.time) else ", t = %.4g s" % s.time
    ax.set_title(a.title or "%s: %s (step %d%s)" % (os.path.basename(a.snapshot), a.field, s.step, t),
                 fontsize=9)
    fig.tight_layout()
    tmp = a.output + ".tmp.%d" % os.getpid()
    fig.savefig(tmp, format="png")
    os.replace(tmp, a.output)  # appears whole or not at all
    return 0


if __name__ == "__main__":
    sys.exit(main())

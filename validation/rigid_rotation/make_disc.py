#!/usr/bin/python3
"""Write the particle file of the rigid-rotation patch test (configs/data/rotating_disc_2d.h5):
a disc of radius R on a square lattice (cell centres within R), rho 1, m = rho dx^2,
h = 1.3 dx, e = 0, velocity omega z x r.  Run: make_disc.py [OUT.h5] [--dx DX]."""
import argparse
import os

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("out", nargs="?", default=os.path.join(here, "..", "..", "configs", "data",
                                                           "rotating_disc_2d.h5"))
    ap.add_argument("--radius", type=float, default=0.1)
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--omega", type=float, default=10.0)
    a = ap.parse_args()
    k = np.arange(-int(a.radius / a.dx) - 1, int(a.radius / a.dx) + 1) + 0.5
    gx, gy = np.meshgrid(k * a.dx, k * a.dx)
    x, y = gx.ravel(), gy.ravel()
    inside = x ** 2 + y ** 2 < a.radius ** 2
    x, y = x[inside], y[inside]
    n = len(x)
    pos = np.column_stack([x, y, np.zeros(n)])
    vel = np.column_stack([-a.omega * y, a.omega * x, np.zeros(n)])
    tmp = a.out + ".tmp"
    with h5py.File(tmp, "w") as f:
        g = f.create_group("particles")
        g["position"] = pos
        g["velocity"] = vel
        g["rho"] = np.ones(n)
        g["e"] = np.zeros(n)
        g["m"] = np.full(n, a.dx ** 2)
        g["h"] = np.full(n, 1.3 * a.dx)
        g["material"] = np.zeros(n, dtype=np.int32)
        g.attrs["format"] = "armando-particles"
        g.attrs["layout_version"] = 1
        g.attrs["dim"] = 2
        g.attrs["n_real"] = n
        g.attrs["count"] = n
        g.attrs["material_names"] = ["gas"]
    os.replace(tmp, a.out)
    print("%s: %d particles, R %g, dx %g, omega %g" % (a.out, n, a.radius, a.dx, a.omega))


if __name__ == "__main__":
    main()

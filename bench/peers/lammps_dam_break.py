#!/usr/bin/env python3
"""Write armando's 3D dam break as a LAMMPS SPH case (data file and input script).

The particles are armando's own: the step-0 snapshot of the case (positions, mass,
density, kind) that `armando run CASE --steps 0` writes, so both codes start from the same
set. Matched to armando's case (bench/dam_break_3d.yaml):

  kernel support   LAMMPS's Lucy kernel has support equal to its cut-off: cut = 2 h (armando's
                   cubic-spline support, h = sqrt(3) dp)
  viscosity        Monaghan's alpha: LAMMPS's term scales with its cut-off (2 h) where armando's
                   scales with h, so alpha_LAMMPS = alpha / 2 = 0.05
  sound speed      c0 = 34.22 m/s, rho0 = 1000 kg/m^3 (LAMMPS: Tait, gamma 7; armando: linear;
                   the same work per pair)
  gravity, dt      9.81 m/s^2 along -z, dt = 8e-5 s
  walls            type 2, fix sph/stationary (density and energy evolve, no motion)
  neighbours       Verlet list, skin 0.2 of the cut-off, checked every step; newton on (half
                   list)
  ranks            split along x (processors P 1 1), balanced once by particle count after
                   reading (all the fluid starts at x < 0.4 m)

  python3 bench/peers/lammps_dam_break.py SNAPSHOT.csv OUT_DIR

writes OUT_DIR/data.dam_break and OUT_DIR/in.dam_break (run with -var steps N -var px P).
"""
import csv
import math
import sys

RHO0, C0, ALPHA_ARMANDO = 1000.0, 34.22, 0.1
G, DT = 9.81, 8.0e-5


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    snap, out = sys.argv[1], sys.argv[2]
    with open(snap, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{snap}: no particles")
    for key in ("x", "y", "z", "m", "rho", "h", "kind"):
        if key not in rows[0]:
            sys.exit(f"{snap}: no column '{key}' (write position, m, rho, h and kind)")
    h = float(rows[0]["h"])
    if any(abs(float(r["h"]) - h) > 1e-12 * h for r in rows):
        sys.exit(f"{snap}: h varies; LAMMPS's sph/taitwater takes one cut-off per type pair")
    masses = {float(r["m"]) for r in rows}
    if len(masses) != 1:
        sys.exit(f"{snap}: masses vary; this converter gives one mass per type")
    mass = masses.pop()
    cut = 2.0 * h
    lo = [min(float(r[k]) for r in rows) - 2 * cut for k in "xyz"]
    hi = [max(float(r[k]) for r in rows) + 2 * cut for k in "xyz"]
    hi[2] += 0.3  # room for the splash above the walls
    n_wall = sum(1 for r in rows if r["kind"] != "0")

    with open(f"{out}/data.dam_break", "w") as f:
        f.write(f"armando dam break ({len(rows)} particles, {n_wall} walls) from {snap}\n\n")
        f.write(f"{len(rows)} atoms\n2 atom types\n\n")
        for a, b, k in zip(lo, hi, "xyz"):
            f.write(f"{a:.9g} {b:.9g} {k}lo {k}hi\n")
        f.write(f"\nMasses\n\n1 {mass:.17g}\n2 {mass:.17g}\n\nAtoms # sph\n\n")
        for i, r in enumerate(rows, 1):
            t = 1 if r["kind"] == "0" else 2
            # id type rho esph cv x y z
            f.write(f"{i} {t} {float(r['rho']):.17g} 0 1 {r['x']} {r['y']} {r['z']}\n")

    with open(f"{out}/in.dam_break", "w") as f:
        f.write(f"""# armando's dam break in LAMMPS (written by bench/peers/lammps_dam_break.py)
# lmp -in in.dam_break -var steps N -var px P
units          si
dimension      3
atom_style     sph
boundary       f f f
newton         on
processors     ${{px}} 1 1
read_data      data.dam_break
balance        1.0 shift x 20 1.01
group          fluid type 1
group          walls type 2
pair_style     sph/taitwater
pair_coeff     * * {RHO0} {C0} {ALPHA_ARMANDO / 2} {cut:.10g}
fix            g fluid gravity {G} vector 0 0 -1
fix            move fluid sph
fix            still walls sph/stationary
timestep       {DT}
neighbor       {0.2 * cut:.10g} bin
neigh_modify   every 1 delay 0 check yes
thermo         100000
run            ${{steps}}
""")
    print(f"{out}: {len(rows)} atoms ({n_wall} walls), cut-off {cut:.6g} m, mass {mass:.6g} kg")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Write the 3D dam break case (DualSPHysics CaseDambreak) for a particle spacing dp.

Every particle sits on one lattice of spacing dp with nodes at integer multiples of dp, so
the wall layers and the water share the lattice exactly as DualSPHysics's GenCase fills
them. Walls are single layers of fixed particles (boundary fixed_particles): floor z = 0,
side walls x = 0, x = L, y = 0, y = W, and the obstacle's five outer faces. Thin box regions
at half-node margins pick exactly one plane of nodes each.

  python3 bench/make_dam_break.py                 # dp = 0.0085 m -> bench/dam_break_3d.yaml
  python3 bench/make_dam_break.py --dp 0.017 -o /tmp/dam_coarse.yaml
"""
import argparse
import math

TANK = (1.6, 0.67, 0.4)           # interior [m]
WATER = (0.4, 0.67, 0.3)          # column from the origin corner [m]
OBST_LO = (0.9, 0.24, 0.0)        # obstacle box [m]
OBST_HI = (1.02, 0.36, 0.45)
RHO0, C0 = 1000.0, 34.22          # water [kg/m^3], numerical sound speed [m/s]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dp", type=float, default=0.0085)
    ap.add_argument("--end", type=float, default=1.0, help="end time [s]")
    ap.add_argument("--frame", type=float, default=0.05, help="snapshot interval [s]")
    ap.add_argument("-o", "--output", default="bench/dam_break_3d.yaml")
    a = ap.parse_args()
    dp = a.dp
    # Fixed dt at CFL ~0.2 on h (c0 + 2.4 m/s surge): 8e-5 s at dp = 0.0085, scaled with dp.
    dt = 8.0e-5 * dp / 0.0085
    frame_steps = max(1, round(a.frame / dt))
    dt = a.frame / frame_steps  # whole steps per frame, so snapshots fall on k * frame
    steps = round(a.end / dt)

    nx, ny, nz = (round(t / dp) for t in TANK)         # wall planes at node nx, ny; walls up to nz
    wx, wy, wz = (math.floor(t / dp + 1e-9) for t in WATER)
    ox0, oy0 = (round(t / dp) for t in OBST_LO[:2])
    ox1, oy1, oz = (round(t / dp) for t in OBST_HI)

    def v(x):
        return "[" + ", ".join(f"{t * dp:.6g}" for t in x) + "]"

    def box(lo, hi, wall):
        s = (f"  - {{shape: box, min: {v(lo)}, max: {v(hi)}, dx: {dp:g}, offset: node, "
             f"h_factor: 1.7320508, material: water")
        return s + (", kind: wall, exclusive: true}" if wall else "}")

    regions = [
        f"  # water column: nodes dp .. {wx * dp:.4g} x dp .. {(ny - 1) * dp:.4g} x dp .. {wz * dp:.4g} m",
        box((1, 1, 1), (wx + .5, ny - .5, wz + .5), False),
        f"  # tank: floor z = 0; side walls x = 0, {nx * dp:.4g}; y = 0, {ny * dp:.4g}; up to z = {nz * dp:.4g} m",
        box((0, 0, 0), (nx + .5, ny + .5, .5), True),
        box((0, 0, 1), (.5, ny + .5, nz + .5), True),
        box((nx, 0, 1), (nx + .5, ny + .5, nz + .5), True),
        box((1, 0, 1), (nx - .5, .5, nz + .5), True),
        box((1, ny, 1), (nx - .5, ny + .5, nz + .5), True),
        f"  # obstacle surface: x = {ox0 * dp:.4g} .. {ox1 * dp:.4g}, y = {oy0 * dp:.4g} .. {oy1 * dp:.4g}, "
        f"top z = {oz * dp:.4g} m",
        box((ox0, oy0, 1), (ox0 + .5, oy1 + .5, oz + .5), True),
        box((ox1, oy0, 1), (ox1 + .5, oy1 + .5, oz + .5), True),
        box((ox0 + 1, oy0, 1), (ox1 - .5, oy0 + .5, oz + .5), True),
        box((ox0 + 1, oy1, 1), (ox1 - .5, oy1 + .5, oz + .5), True),
        box((ox0 + 1, oy0 + 1, oz), (ox1 - .5, oy1 - .5, oz + .5), True),
    ]
    n_fluid = wx * (ny - 1) * wz
    n_wall = ((nx + 1) * (ny + 1) + 2 * (ny + 1) * nz + 2 * (nx - 1) * nz +
              2 * (oy1 - oy0 + 1) * oz + 2 * (ox1 - ox0 - 1) * oz + (ox1 - ox0 - 1) * (oy1 - oy0 - 1))
    text = f"""# 3D dam break with an obstacle: DualSPHysics's CaseDambreak (examples/main/01_DamBreak),
# written by bench/make_dam_break.py --dp {dp:g}. SI units.
# Tank interior 1.6 x 0.67 x 0.4 m, water column 0.4 x 0.67 x 0.3 m at x = 0, obstacle
# (0.9, 0.24, 0) - (1.02, 0.36, 0.45) m. dp = {dp:g} m, h = sqrt(3) dp (DualSPHysics coefh 1:
# h = coefh sqrt(3 dp^2)), cubic spline, continuity density, Monaghan viscosity alpha 0.1,
# linear weakly compressible EOS p = rho0 c0^2 (rho/rho0 - 1), c0 = {C0} m/s, gravity.
# Walls: one layer of fixed particles (DualSPHysics DBC; boundary fixed_particles).
# {n_fluid} fluid + {n_wall} wall = {n_fluid + n_wall} particles.
# dt = {dt:.6g} s fixed (Courant (c0 + 2.4 m/s) dt / h = {(C0 + 2.4) * dt / (1.7320508 * dp):.3f}),
# {frame_steps} steps per snapshot ({a.frame} s), {steps} steps to t = {a.end} s.
name: dam_break_3d
dimension: 3
kernel: cubic_spline
nnps: {{type: linked_list, reorder_every: 20}}
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: {dt:.9g}
  steps: {steps}
materials:
  water: {{eos: polynomial, rho0: {RHO0}, a1: {RHO0 * C0 * C0:.6g}}}
particles:
""" + "\n".join(regions) + f"""
terms:
  - {{type: pressure, form: squares}}
  - {{type: artificial_viscosity, alpha: 0.1, beta: 0.0}}
  - {{type: gravity}}
boundaries:
  - {{type: fixed_particles}}
output:
  checkpoint: false
  writers:
    - {{type: csv, every: {frame_steps}, fields: [position, kind]}}
"""
    with open(a.output, "w") as f:
        f.write(text)
    print(f"{a.output}: {n_fluid + n_wall} particles ({n_fluid} fluid), dt {dt:.4g} s, {steps} steps")


if __name__ == "__main__":
    main()

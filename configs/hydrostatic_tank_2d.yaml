# Hydrostatic tank (2D): water 0.1 m wide and H = 0.2 m deep at rest in an open tank of ghost
# (mirror) walls under gravity; after settling p = rho g (H - y) (the ghost walls' test,
# tests/integration/ghost_walls_test.cpp, checks 2 % over the interior; measured 0.9 %).
# 10 x 20 particles, dx = 0.01 m, c0 = 20 m/s (ten times sqrt(g H)), 10,000 steps of 1e-4 s.
name: hydrostatic_tank_2d
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 1.0e-4, steps: 10000}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.2], dx: 0.01, h_factor: 1.3, material: water}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.5, beta: 0.0}
  - {type: gravity}
boundaries:
  # gravity: the hydrostatic ghost pressure across the floor (Adami et al. 2012)
  - {type: ghost, shape: box, min: [0, 0], max: [0.1, 0.3], open: [ymax], gravity: [0, -9.81]}
output:
  checkpoint: false
  writers: [{type: csv, every: 1000}]

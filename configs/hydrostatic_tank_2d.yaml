# Hydrostatic tank (2D): water 0.1 m wide and H = 0.2 m deep at rest in an open tank of ghost
# (mirror) walls under gravity; after settling p = rho g (H - y)
# (validation/hydrostatic/compare_hydrostatic.py; the ghost walls' test,
# tests/integration/ghost_walls_test.cpp, checks the undamped column's time average).
# 10 x 20 particles, dx = 0.01 m, c0 = 20 m/s (ten times sqrt(g H)).
# Settling: started at uniform density the column drops and rings at its acoustic period
# 4H/c0 = 0.04 s, at first with the full hydrostatic amplitude, and the artificial viscosity
# alone damps that slowly (+-40 % of rho g H left after 1 s). A laminar viscosity of 300 Pa s
# (nu = 0.3 m^2/s) damps the fundamental mode at nu k^2 = 18 /s (k = pi/2H) and leaves the
# equilibrium untouched (no shear at rest): +-0.2 % after 0.6 s. Its diffusion limit
# 0.125 h^2/nu = 7e-5 s sets dt.
name: hydrostatic_tank_2d
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 5.0e-5, steps: 12000}     # t = 0.6 s
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 4.0e5, viscosity: 300.0}
particles:
  - {shape: box, min: [0, 0], max: [0.1, 0.2], dx: 0.01, h_factor: 1.3, material: water}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.5, beta: 0.0}
  - {type: gravity}
  - {type: laminar_viscosity}        # settling damper (above)
boundaries:
  # gravity: the hydrostatic ghost pressure across the floor (Adami et al. 2012)
  - {type: ghost, shape: box, min: [0, 0], max: [0.1, 0.3], open: [ymax], gravity: [0, -9.81]}
output:
  checkpoint: false
  writers: [{type: csv, every: 200}]

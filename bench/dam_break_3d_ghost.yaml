# 3D dam break with an obstacle: DualSPHysics's CaseDambreak (examples/main/01_DamBreak),
# written by bench/make_dam_break.py --dp 0.0085. SI units.
# Tank interior 1.6 x 0.67 x 0.4 m, water column 0.4 x 0.67 x 0.3 m at x = 0, obstacle
# (0.9, 0.24, 0) - (1.02, 0.36, 0.45) m. dp = 0.0085 m, h = sqrt(3) dp (DualSPHysics coefh 1:
# h = coefh sqrt(3 dp^2)), cubic spline, continuity density, Monaghan viscosity alpha 0.1,
# linear weakly compressible EOS p = rho0 c0^2 (rho/rho0 - 1), c0 = 34.22 m/s, gravity.
# Walls: ghost (mirror) particles, free slip, half a spacing beyond the outer fluid nodes
# (the fixed-particle case has its wall layer a whole spacing beyond): the tank a box open at the top, the
# obstacle a box with the fluid outside (reaching below the floor). Made from dam_break_3d.yaml.
# 128310 fluid particles, no wall particles.
# dt = 8e-05 s fixed (Courant (c0 + 2.4 m/s) dt / h = 0.199),
# 625 steps per snapshot (0.05 s), 12500 steps to t = 1.0 s.
name: dam_break_3d_ghost
dimension: 3
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 20}
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 8e-05
  steps: 12500
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 1.17101e+06}
particles:
  # water column: nodes dp .. 0.3995 x dp .. 0.663 x dp .. 0.2975 m
  - {shape: box, min: [0.0085, 0.0085, 0.0085], max: [0.40375, 0.66725, 0.30175], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: ghost, shape: box, min: [0.00425, 0.00425, 0.00425], max: [1.59375, 0.66725, 1.0], open: [zmax], gravity: [0, 0, -9.81]}
  - {type: ghost, shape: box, side: outside, min: [0.89675, 0.23375, -1.0], max: [1.02425, 0.36125, 0.45475]}
  # short-range backstop (half a spacing) for particles at ~zero pressure, as in the 2D case
  - {type: repulsive, shape: box, min: [0.00425, 0.00425, 0.00425], max: [1.59375, 0.66725, 1.0], open: [zmax], D: 15.0, r0: 0.00425}
  - {type: repulsive, shape: box, side: outside, min: [0.89675, 0.23375, -1.0], max: [1.02425, 0.36125, 0.45475], D: 15.0, r0: 0.00425}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 625, fields: [position, kind]}

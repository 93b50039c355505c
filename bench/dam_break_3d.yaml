# 3D dam break with an obstacle: DualSPHysics's CaseDambreak (examples/main/01_DamBreak),
# written by bench/make_dam_break.py --dp 0.0085. SI units.
# Tank interior 1.6 x 0.67 x 0.4 m, water column 0.4 x 0.67 x 0.3 m at x = 0, obstacle
# (0.9, 0.24, 0) - (1.02, 0.36, 0.45) m. dp = 0.0085 m, h = sqrt(3) dp (DualSPHysics coefh 1:
# h = coefh sqrt(3 dp^2)), cubic spline, continuity density, Monaghan viscosity alpha 0.1,
# linear weakly compressible EOS p = rho0 c0^2 (rho/rho0 - 1), c0 = 34.22 m/s, gravity.
# Walls: one layer of fixed particles (DualSPHysics DBC; boundary fixed_particles).
# 128310 fluid + 43355 wall = 171665 particles.
# dt = 8e-05 s fixed (Courant (c0 + 2.4 m/s) dt / h = 0.199),
# 625 steps per snapshot (0.05 s), 12500 steps to t = 1.0 s.
name: dam_break_3d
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
  # tank: floor z = 0; side walls x = 0, 1.598; y = 0, 0.6715; up to z = 0.3995 m
  - {shape: box, min: [0, 0, 0], max: [1.60225, 0.67575, 0.00425], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0, 0, 0.0085], max: [0.00425, 0.67575, 0.40375], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [1.598, 0, 0.0085], max: [1.60225, 0.67575, 0.40375], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.0085, 0, 0.0085], max: [1.59375, 0.00425, 0.40375], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.0085, 0.6715, 0.0085], max: [1.59375, 0.67575, 0.40375], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  # obstacle surface: x = 0.901 .. 1.02, y = 0.238 .. 0.357, top z = 0.4505 m
  - {shape: box, min: [0.901, 0.238, 0.0085], max: [0.90525, 0.36125, 0.45475], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [1.02, 0.238, 0.0085], max: [1.02425, 0.36125, 0.45475], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.9095, 0.238, 0.0085], max: [1.01575, 0.24225, 0.45475], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.9095, 0.357, 0.0085], max: [1.01575, 0.36125, 0.45475], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.9095, 0.2465, 0.4505], max: [1.01575, 0.35275, 0.45475], dx: 0.0085, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 625, fields: [position, kind]}

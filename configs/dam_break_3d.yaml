# 3D dam break with an obstacle, DualSPHysics-style: Tait water and density diffusion.
# The geometry of DualSPHysics's CaseDambreak (tank 1.6 x 0.67 x 0.4 m, water column
# 0.4 x 0.67 x 0.3 m at x = 0, obstacle (0.9, 0.24, 0) - (1.02, 0.36, 0.45) m), made with
#   python3 bench/make_dam_break.py --dp 0.016 --frame 0.1
# and then given DualSPHysics's own fluid model instead of the benchmark's linear EOS:
# Tait EOS p = B ((rho/rho0)^7 - 1), B = rho0 c0^2 / 7, c0 = 34.22 m/s (10x the surge speed
# sqrt(2 g 0.3)), and Fourtakas et al. (2019) density diffusion, delta = 0.1, which keeps the
# weakly compressible pressure field smooth. The full-size benchmark (171,665 particles) is
# bench/dam_break_3d.yaml.
# dp = 0.016 m, h = sqrt(3) dp, cubic spline, Monaghan viscosity alpha 0.1, one layer of
# fixed wall particles. 18,450 fluid + 12,325 wall = 30,775 particles.
# dt = 1.506e-4 s fixed (Courant (c0 + 2.4 m/s) dt / h = 0.199), 6640 steps to t = 1.0 s,
# a snapshot every 0.1 s. SI units.
name: dam_break_3d
dimension: 3
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 20}
density: {type: continuity, diffusion: fourtakas, delta: 0.1}
smoothing: constant
integrator: leapfrog
time:
  dt: 0.00015060241
  steps: 6640
materials:
  water: {eos: tait, rho0: 1000.0, c0: 34.22, gamma: 7}
particles:
  # water column: nodes dp .. 0.4 x dp .. 0.656 x dp .. 0.288 m
  - {shape: box, min: [0.016, 0.016, 0.016], max: [0.408, 0.664, 0.296], dx: 0.016, offset: node, h_factor: 1.7320508, material: water}
  # tank: floor z = 0; side walls x = 0, 1.6; y = 0, 0.672; up to z = 0.4 m
  - {shape: box, min: [0, 0, 0], max: [1.608, 0.68, 0.008], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0, 0, 0.016], max: [0.008, 0.68, 0.408], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [1.6, 0, 0.016], max: [1.608, 0.68, 0.408], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.016, 0, 0.016], max: [1.592, 0.008, 0.408], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.016, 0.672, 0.016], max: [1.592, 0.68, 0.408], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  # obstacle surface: x = 0.896 .. 1.024, y = 0.24 .. 0.352, top z = 0.448 m
  - {shape: box, min: [0.896, 0.24, 0.016], max: [0.904, 0.36, 0.456], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [1.024, 0.24, 0.016], max: [1.032, 0.36, 0.456], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.912, 0.24, 0.016], max: [1.016, 0.248, 0.456], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.912, 0.352, 0.016], max: [1.016, 0.36, 0.456], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.912, 0.256, 0.448], max: [1.016, 0.344, 0.456], dx: 0.016, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output:
  checkpoint: false
  writers:
    - {type: hdf5, every: 664, fields: [position, velocity, p, kind]}
  statistics: {every: 166}

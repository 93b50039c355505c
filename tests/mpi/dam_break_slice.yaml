# A thin 3D slice of the dam break (bench/dam_break_3d.yaml's physics: cubic spline,
# continuity density, Monaghan viscosity, linear weakly compressible water, gravity, one
# layer of fixed wall particles) for the distributed-run tests: 0.3 x 0.04 x 0.2 m tank,
# 0.12 x 0.04 x 0.12 m column, dp = 0.01 m; 1,947 particles.
name: dam_break_slice
dimension: 3
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 20}
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 1.0e-4
  steps: 200
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 1.17101e+06}
particles:
  - {shape: box, min: [0.01, 0.01, 0.01], max: [0.125, 0.035, 0.125], dx: 0.01, offset: node, h_factor: 1.7320508, material: water}
  - {shape: box, min: [0, 0, 0], max: [0.305, 0.045, 0.005], dx: 0.01, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0, 0, 0.01], max: [0.005, 0.045, 0.205], dx: 0.01, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.3, 0, 0.01], max: [0.305, 0.045, 0.205], dx: 0.01, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.01, 0, 0.01], max: [0.295, 0.005, 0.205], dx: 0.01, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
  - {shape: box, min: [0.01, 0.04, 0.01], max: [0.295, 0.045, 0.205], dx: 0.01, offset: node, h_factor: 1.7320508, material: water, kind: wall, exclusive: true}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
parallel: {rebalance_every: 5, rebalance_threshold: 0.02}
output:
  writers: []

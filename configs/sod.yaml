# 1D shock tube of Liu & Liu (2003, §4.6), the book code's own test:
# 400 particles on [-0.6, 0.6]; 320 at x < 0 (rho 1, p 1, e 2.5, dx 0.001875) and
# 80 at x > 0 (rho 0.25, p 0.1795, e 1.795, dx 0.0075); equal masses 0.001875;
# h = 0.015; ideal gas gamma 1.4; dt 0.005, 40 steps to t = 0.2.
# Compare with validation/sod/compare_sod.py (exact Riemann solution).
name: sod
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time:
  dt: 0.005
  steps: 40
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [-0.6], max: [-0.0009], dx: 0.001875, offset: node, rho: 1.0, e: 2.5, h: 0.015}
  - {shape: box, min: [0.0075], max: [0.604], dx: 0.0075, offset: node, rho: 0.25, e: 1.795, h: 0.015}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
output:
  writers:
    - {type: csv, every: 40}

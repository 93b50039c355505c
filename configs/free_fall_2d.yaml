# Patch test: free fall of a pressure-free cloud under gravity (2D).
# A 0.1 m x 0.1 m square of gas at e = 0 (so p = 0: no pair force but the artificial
# viscosity's, which is off for pairs that do not approach) falls from rest under g = 9.81
# m/s^2 along -y. Every particle must follow y = y0 - g t^2/2, x = x0, v_y = -g t: the
# leap-frog is exact for a constant acceleration, so the answer holds to round-off.
# Compare: validation/free_fall/compare_free_fall.py (step 0 against the last snapshot).
# 20 x 20 particles; the full suite variant sets dx = 0.0025 (1,600 particles).
name: free_fall_2d
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time: {dt: 2.5e-4, steps: 800}        # t = 0.2 s, a fall of 0.1962 m
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [0.0, 0.0], max: [0.1, 0.1], dx: 0.005, h_factor: 1.3, rho: 1.0, e: 0.0}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
  - {type: gravity, g: [0.0, -9.81, 0.0]}
output:
  checkpoint: false
  writers: [{type: csv, every: 800}]

# Spherical (3D) Sedov-Taylor blast in a free gas ball; validation/sedov/compare_sedov.py --dim 3.
# Ideal gas gamma 1.4, rho0 = 1, ambient e = 1e-5 (p = 4e-6: the strong-shock limit holds).
# E = 1 is put in as a Gaussian of specific energy, sigma = 1 dx, whose lattice sum of m e
# equals E to round-off (the aliasing error ~ exp(-2 pi^2 sigma^2/dx^2) ~ 3e-9):
#   heat_peak_e = E / (rho0 (2 pi)^(3/2) sigma^3).
# At t = 0.03 the exact shock is at R = 1.03278 (E t^2/rho0)^(1/5) = 0.2540, well inside the
# free edge at 0.4 (the comparison bins reach 1.5 R = 0.381). Dimensionless units.
# This file is the full resolution: dx = 0.02 (33,398 particles, R/dx = 12.7); the quick
# suite variant sets dx = 0.04 (4,169 particles) with the matching heat_sigma and heat_peak_e.
name: sedov3d
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: summation
# h follows the local spacing: the shell is compressed 6x, the core is almost empty.
smoothing: {type: density, factor: 1.3}
integrator: leapfrog
time:
  dt: 2.5e-5        # CFL: 0.3 h / c in the hot core (c = 67 at the start, h = 0.026) = 1.2e-4
  steps: 1200       # t = 0.03
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.4, dx: 0.02, offset: cell, rho: 1.0,
     e: 1.0e-5, h_factor: 1.3,
     heat_peak_e: 7936.704492, heat_sigma: 0.02, heat_centre: [0.0, 0.0, 0.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 600}

# Cylindrical (2D) Sedov-Taylor blast in a free gas disc; validation/sedov/compare_sedov.py.
# Ideal gas gamma 1.4, rho0 = 1, ambient e = 1e-5 (p = 4e-6: the strong-shock limit holds,
# the Sedov solution neglects the ambient pressure). E = 1 per unit depth is put in as a
# Gaussian of specific energy, sigma = 1 dx, so the lattice sum of m e equals E to round-off
# (Poisson summation: the aliasing error ~ exp(-2 pi^2 sigma^2/dx^2) ~ 3e-9):
#   heat_peak_e = E / (rho0 2 pi sigma^2) = 1 / (2 pi 1e-4) = 1591.549 J/kg.
# Disc radius 0.5; at t = 0.1 the exact shock is at R = 1.00402 (E t^2/rho0)^(1/4) = 0.3175,
# well inside the free edge (the ambient sound speed 2.4e-3 lets the edge barely move).
# Dimensionless units.
name: sedov2d
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: summation
# h follows the local spacing: the shell is compressed 6x, the core is almost empty.
smoothing: {type: density, factor: 1.3}
integrator: leapfrog
time:
  dt: 5.0e-5        # CFL: 0.3 h / c in the hot core (c ~ 30 at the start) ~ 1.3e-4
  steps: 2000       # t = 0.1
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: sphere, centre: [0.0, 0.0], radius: 0.5, dx: 0.01, offset: cell, rho: 1.0,
     e: 1.0e-5, h_factor: 1.3,
     heat_peak_e: 1591.549431, heat_sigma: 0.01, heat_centre: [0.0, 0.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 500}

# 3D gas sphere expanding into vacuum: ideal gas gamma 1.4, rho 1, uniform e = 1 (p = 0.4,
# c = 0.748), at rest. No walls, no ghosts: the free surface is the vacuum boundary.
# Conservative forms only (squares pressure form with the p dV work in the v_ij form,
# Monaghan artificial viscosity, continuity density), so mass, momentum and kinetic +
# internal energy are conserved by the pair sums; the conservation test
# (tests/integration/conservation_test.cpp) checks them over 1,000 steps.
# Radius 0.1, dx 0.016: 1,018 particles. Dimensionless units.
name: gas_sphere
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 5.0e-4        # CFL 0.3 h/c = 0.3 * 0.0208 / 0.748 = 8.3e-3; 1,000 steps to t = 0.5
  steps: 1000
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: sphere, centre: [0.0, 0.0, 0.0], radius: 0.1, dx: 0.016, offset: cell,
     rho: 1.0, e: 1.0, h_factor: 1.3}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 200}

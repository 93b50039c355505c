# Shock Hugoniot of copper (1D, uniaxial strain, hydrodynamic: no strength): symmetric impact.
# Two columns of 10 mm meet at x = 0 at +-u_p = 500 m/s; by symmetry x = 0 is a rigid wall,
# so each half is a piston problem (see configs/hugoniot_mercury_1d.yaml):
#   U_s = c0 + s u_p,  rho1 = rho0 U_s / (U_s - u_p),  p1 = rho0 U_s u_p.
# Shock EOS of copper (Marsh 1980; Steinberg 1996): rho0 8930, c0 3940 m/s, s 1.49,
# Gamma0 2.0. Here U_s = 4685 m/s, rho1 = 9996.9 kg/m^3, p1 = 20.92 GPa; the fronts move out
# at U_s - u_p = 4185 m/s, 5.0 mm at 1.2 us. The deviatoric strength of copper (~0.1 GPa)
# is 0.5 % of p1 and is left out: this case tests the EOS and the shock capture.
# Compare: validation/hugoniot/compare_hugoniot.py. Full resolution (dx = 10 um, 2,000
# particles); the quick suite variant sets dx 40 um with dt x 4 and steps / 4.
name: hugoniot_copper_1d
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 4.0e-10        # CFL: 0.3 h / (c + |v|) = 5.0e-10 s (armando's check at the start)
  steps: 3000        # t = 1.2 us; snapshots at 0.6 and 1.2 us
materials:
  copper: {eos: shock, rho0: 8930.0, c0: 3940.0, gamma0: 2.0, s: 1.49}
particles:
  - {shape: box, min: [-0.01], max: [0.0], dx: 1.0e-5, offset: cell, h_factor: 1.3,
     material: copper, e: 0.0, v: [500.0]}
  - {shape: box, min: [0.0], max: [0.01], dx: 1.0e-5, offset: cell, h_factor: 1.3,
     material: copper, e: 0.0, v: [-500.0]}
terms:
  - {type: pressure, form: squares}
  # Monaghan (1992) viscosity with its shock-tube coefficients: the shock's width is a few h
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 1500}

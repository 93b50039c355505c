# Shock Hugoniot of mercury (1D, uniaxial strain): symmetric impact. Two columns of 10 mm
# meet at x = 0 at +-u_p = 300 m/s; by symmetry the plane x = 0 is a rigid wall, so each
# half is a piston problem in the frame of the piston: a shock runs into the material at
# rest relative to it at U_s = c0 + s u_p and leaves it at rest (lab frame) with
#   rho1 = rho0 U_s / (U_s - u_p),  p1 = rho0 U_s u_p,  e1 = u_p^2 / 2   (Rankine-Hugoniot).
# Shock EOS of mercury (Marsh 1980, LASL Shock Hugoniot Data; as configs/thermal_shock_1d.yaml):
# rho0 13540, c0 1490 m/s, s 2.047, Gamma0 1.96. Here U_s = 2104.1 m/s, rho1 = 15791.5 kg/m^3,
# p1 = 8.547 GPa; the fronts move out at U_s - u_p = 1804.1 m/s, 5.4 mm at 3 us.
# The outer ends are free surfaces of material at (rho0, e = 0, p = 0) moving uniformly:
# they launch nothing. Compare: validation/hugoniot/compare_hugoniot.py.
# This file is the full resolution (dx = 10 um, 2,000 particles); the quick suite variant
# sets dx 40 um with dt x 4 and steps / 4.
name: hugoniot_mercury_1d
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 7.5e-10        # CFL: 0.3 h / (c + |v|) = 9.9e-10 s (armando's check at the start)
  steps: 4000        # t = 3 us; snapshots at 1.5 and 3 us
materials:
  mercury: {eos: shock, rho0: 13540.0, c0: 1490.0, gamma0: 1.96, s: 2.047}
particles:
  - {shape: box, min: [-0.01], max: [0.0], dx: 1.0e-5, offset: cell, h_factor: 1.3,
     material: mercury, e: 0.0, v: [300.0]}
  - {shape: box, min: [0.0], max: [0.01], dx: 1.0e-5, offset: cell, h_factor: 1.3,
     material: mercury, e: 0.0, v: [-300.0]}
terms:
  - {type: pressure, form: squares}
  # Monaghan (1992) viscosity with its shock-tube coefficients: the shock's width is a few h
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 2000}

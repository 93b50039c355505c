# A mercury target heated by a proton beam whose energy deposition FLUKA scored in an R-Z
# USRBIN binning: here configs/data/gaussian_spot.bnn, a Gaussian spot (sigma_r = 3 mm,
# 0.05 GeV/cm^3 per primary on the axis at the entrance, falling by 30 % over the 4 cm)
# written by armando's own USRBIN writer in usbsuw's merged layout (with errors; see
# `armando inspect fluka configs/data/gaussian_spot.bnn`).
# Beam: 3e12 protons in 2 us (the report's NPFLUKA, DTFLUKA): on the axis 2.4e7 J/m^3,
# +1775 J/kg (+12.8 K), a thermal-shock pressure Gamma0 rho0 de = 4.7e7 Pa that relaxes
# towards the free surface (R/c0 = 6.7 us).
# Target: cylinder R = 1 cm, 4 cm long along z, dx = 1 mm (12,576 particles); 50 steps of
# 0.2 us (10 us).
name: fluka_spot_3d
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-7
  steps: 50
materials:
  mercury: {eos: shock, rho0: 13540.0, c0: 1490.0, gamma0: 1.96, s: 2.047,
            min_pressure: -1.5e5, viscosity: 0.0, specific_heat: 139.0}
particles:
  - {shape: cylinder, centre: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.04, dx: 1.0e-3, offset: cell, h_factor: 1.3, material: mercury}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
  - heating
sources:
  - type: fluka
    file: data/gaussian_spot.bnn  # USRBIN, R-Z, GeV/cm^3 per primary
    translation: [0.0, 0.0, 0.0]  # TRFLUKA [m]
    size_factor: 0.01             # SFFLUKA: cm -> m
    energy_factor: 1.602176634e-10  # EFFLUKA: GeV -> J
    primaries: 3.0e12             # NPFLUKA
    profile: constant
    duration: 2.0e-6              # DTFLUKA [s]
output:
  checkpoint: false
  writers:
    - {type: csv, every: 10}
    - {type: ensight, every: 10}

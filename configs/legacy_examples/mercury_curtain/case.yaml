# The 2008 report's third example, "Mercury curtain": the part of a vertically flowing
# mercury curtain (EURISOL) where a 4 mA proton beam deposits the most, 4 cm wide and 8 cm
# long and high, heated for 40 us at up to 320 kW/cm^3; shock EOS with a tensile limit of
# -1.5 bar, where cavitation starts.
# Model: x in [-2, 2] cm (the curtain's thickness), y in [0, 8] cm (along the beam), z in
# [-4, 4] cm (the curtain's height; the flow's own speed does not matter in 40 us).
# dx = 0.755 mm: 53 x 106 x 106 = 595,508 particles, the report's count.
# Heating: mercury_curtain.bnn (USRBIN, Cartesian, made by armando's writer: a Gaussian beam,
# sigma 1 cm, along +y, falling by 30 % across the model; see
# tests/support/usrbin_samples.hpp), 0.08 GeV/cm^3 per proton at the peak: 4 mA =
# 2.5e16 protons/s for 40 us = 1e12 protons give 3.2e11 W/m^3 there (+6.8 K in 40 us).
# dt: the report ran 40 us at dt 5e-7 s; that is c0 dt / h = 0.76 at this resolution,
# beyond the ~0.3 an explicit SPH step is stable at, so this case uses 2e-7 s
# (0.3 h/c0 = 0.3 * 9.8e-4 / 1490 = 2.0e-7 s): 200 steps.
# Reduced variant for the tests: --set particles.0.dx=4e-3 --steps 5.
name: mercury_curtain
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-7
  steps: 200
materials:
  mercury:
    eos: shock
    rho0: 13540.0
    c0: 1490.0
    gamma0: 1.96
    s: 2.047
    min_pressure: -1.5e5   # the report's tensile limit, -1.5 bar
    viscosity: 0.0
    specific_heat: 139.0
particles:
  - {shape: box, min: [-0.02, 0.0, -0.04], max: [0.02, 0.08, 0.04], dx: 7.55e-4,
     offset: cell, h_factor: 1.3, material: mercury}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
  - heating
sources:
  - type: fluka
    file: mercury_curtain.bnn      # USRBIN, GeV/cm^3 per proton
    translation: [0.0, 0.0, 0.0]   # TRFLUKA [m]
    size_factor: 0.01              # SFFLUKA: cm -> m
    energy_factor: 1.602176634e-10  # EFFLUKA: GeV -> J
    primaries: 1.0e12              # NPFLUKA: 4 mA for 40 us
    profile: constant
    duration: 4.0e-5               # DTFLUKA [s]: heated for the whole transient
output:
  checkpoint_every: 50
  writers:
    - {type: ensight, every: 20}
    - {type: hdf5, every: 20}

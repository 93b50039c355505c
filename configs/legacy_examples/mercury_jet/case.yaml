# The 2008 report's second example, "Mercury jet": a free jet of liquid mercury, 2 cm in
# diameter, whose middle is heated by +200 K almost instantaneously (an initial condition of
# the energy field, no FLUKA file), then splashes for 400 us. Shock EOS for mercury.
# dx = 1 mm in a 16 cm long jet gives 50,560 particles, the report's count.
# The jet's own speed (tens of m/s along its axis) does not change the splash; the frame
# moves with the jet, so it is at rest.
# Heated zone: the 4 cm in the middle of the jet, +200 K through c_v = 139 J/(kg K)
# (e = 27,800 J/kg): the thermal shock Gamma0 rho0 e = 7.4e8 Pa, which drives the
# radial splash; the ends are unheated.
# dt: CFL 0.3 h / c0 = 0.3 * 1.3e-3 / 1490 = 2.6e-7 s; 2,000 steps of 2e-7 s = 400 us.
# Reduced variant for the tests: --set particles.0.dx=2.5e-3 (same for 1 and 2) --steps 20.
name: mercury_jet
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-7
  steps: 2000
materials:
  mercury:
    eos: shock
    rho0: 13540.0
    c0: 1490.0
    gamma0: 1.96
    s: 2.047
    min_pressure: -1.5e5
    viscosity: 0.0
    specific_heat: 139.0
particles:
  - {shape: cylinder, centre: [0.0, 0.0, -0.08], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.06, dx: 1.0e-3, h_factor: 1.3, material: mercury}
  - {shape: cylinder, centre: [0.0, 0.0, -0.02], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.04, dx: 1.0e-3, h_factor: 1.3, material: mercury, temperature_rise: 200.0}
  - {shape: cylinder, centre: [0.0, 0.0, 0.02], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.06, dx: 1.0e-3, h_factor: 1.3, material: mercury}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
output:
  checkpoint_every: 500
  writers:
    - {type: ensight, every: 100}
    - {type: hdf5, every: 100}

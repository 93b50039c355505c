# The 2008 report's first example, "Elastic wave": the section of a graphite collimator
# block shrink-fitted in a rigid pipe, 6 cm in diameter with a flat cut, heated by 3.03e13
# electrons deposited in 140 ns, then the pressure wave for 20 us. PUFF EOS, as the report
# (a fluid model: the old code had no strength; configs/graphite_disc_heated_2d.yaml carries
# the deviatoric stress too).
# Section: the disc R = 3 cm less the segment y > 2.2 cm (the free cut); dx = 0.3 mm gives
# 28,890 particles (the report: 27,732). Rigid circular border: three layers of fixed wall
# particles around the arc (1,438); none on the cut, which is free.
# Heating: graphite_section.bnn (USRBIN, Cartesian, made by armando's writer: a Gaussian
# electron spot, sigma 2 mm, 1 cm from the centre towards the cut; see
# tests/support/usrbin_samples.hpp), +200 K at its peak at the end of the 140 ns.
# dt: 1e-8 s, the report's 14 steps for the deposition, kept for the 20 us after it
# (CFL 0.3 h/c = 0.3 * 3.9e-4 / 1870 = 6.3e-8 s); 2,014 steps.
# Reduced variant for the tests: --set particles.0.dx=1.2e-3 --set particles.1.dx=1.2e-3
#   --set particles.1.radius=0.0336 --steps 20.
name: graphite_wave
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 1.0e-8
  steps: 2014
materials:
  graphite:
    eos: puff
    rho0: 1830.0
    a1: 6.4e9          # bulk modulus, E 11.5 GPa and nu 0.2 (docs/solids.md)
    gamma0: 0.059
    h0: 0.059
    es: 5.97e7         # sublimation enthalpy 716.7 kJ/mol / 12.011 g/mol
    viscosity: 0.0
    specific_heat: 710.0
particles:
  - {shape: sphere, centre: [0.0, 0.0], radius: 0.03, dx: 3.0e-4, h_factor: 1.3,
     material: graphite, cut_point: [0.0, 0.022], cut_normal: [0.0, 1.0]}
  # The rigid pipe: the ring 3 dx wide outside the disc (the disc's points are taken).
  - {shape: sphere, centre: [0.0, 0.0], radius: 0.0309, dx: 3.0e-4, h_factor: 1.3,
     material: graphite, kind: wall, cut_point: [0.0, 0.022], cut_normal: [0.0, 1.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
  - heating
boundaries:
  - {type: fixed_particles}
sources:
  - type: fluka
    file: graphite_section.bnn   # USRBIN, GeV/cm^3 per electron
    translation: [0.0, 0.0, 0.0]   # TRFLUKA [m]
    size_factor: 0.01              # SFFLUKA: cm -> m
    energy_factor: 1.602176634e-10  # EFFLUKA: GeV -> J
    primaries: 3.03e13             # NPFLUKA
    profile: constant
    duration: 1.4e-7               # DTFLUKA [s]
output:
  checkpoint_every: 500
  writers:
    - {type: ensight, every: 100}
    - {type: hdf5, every: 100}

# A beam-heated isotropic graphite disc (2D, plane strain), after the 2008 report's 2D
# example: a 6 cm diameter section, the beam deposited in its core faster than a wave
# crosses it (140 ns against the 11 us the longitudinal wave takes to the rim), here as an
# instantaneous Gaussian deposit, +100 K on the axis (71 kJ/kg at c_v 710 J/(kg K)), sigma
# 3 mm. Heated at constant volume the core is compressed (p = Gamma rho e, 7.7 MPa on the
# axis); the compression runs outwards at the longitudinal speed
# c_L = sqrt((K + 4G/3)/rho) = 2.65 km/s, not the bulk 1.87 km/s a fluid model carries, and
# the hot core, held by the cold ring around it, leaves a tensile hoop stress S_theta - p
# at the rim. The rim is free here (the report shrink-fits the block in a rigid pipe).
# Material: docs/solids.md (graphite: PUFF + elastic with a tensile limit). Compared by
# validation/graphite_disc/compare_graphite_disc.py (validation/cases.yaml). SI units.
name: graphite_disc_heated_2d
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 7.0e-8         # CFL (the stress term's elastic-wave limit): 0.3 h/c_L = 7.37e-8 s
  steps: 286         # 20 us, the report's wave-propagation time; snapshots at 3.5, 7, ... us
materials:
  graphite:
    eos: puff
    rho0: 1830.0
    a1: 6.4e9          # bulk modulus K = E/(3(1 - 2 nu)), E 11.5 GPa, nu 0.2
    gamma0: 0.059      # Grueneisen 3 alpha K/(rho c_v), alpha 4e-6 1/K
    h0: 0.059
    es: 5.97e7         # sublimation enthalpy 716.7 kJ/mol / 12.011 g/mol
    specific_heat: 710.0
    strength: {type: elastic, shear_modulus: 4.8e9, tensile_strength: 3.0e7}
particles:
  - {shape: sphere, centre: [0.0, 0.0], radius: 0.03, dx: 5.0e-4, h_factor: 1.3,
     material: graphite, heat_peak_temperature: 100.0, heat_sigma: 3.0e-3,
     heat_centre: [0.0, 0.0]}
terms:
  - {type: stress, artificial_stress: 0.3}
  - {type: artificial_viscosity, alpha: 0.5, beta: 1.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 50}

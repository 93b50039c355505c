# Thermal shock from a FLUKA binning (validation case `thermal_shock_fluka`).
# A laterally confined mercury column (1D: uniaxial strain), 10 cm long, at rest. The slab
# |x| < 1 cm is heated uniformly by a USRBIN binning (configs/data/thermal_shock_slab.bnn,
# written by armando's own USRBIN writer; 1e12 primaries give 100 J/kg) within 0.1 us,
# far quicker than sound crosses it (a / c0 = 6.7 us). At constant density the pressure
# rises by p0 = Gamma0 rho0 de = 1.96 * 13540 * 100 = 2.654e6 Pa; the step then splits
# into two waves of p0/2 leaving at c0 = 1490 m/s. At 10 us they are centred at
# +-1.49 cm, clear of the slab and of the free ends (+-5 cm).
# Lattice: dx = 0.1 mm (1000 particles), h = 1.3 dx; dt = 2e-8 s (0.23 h / c0), 500 steps.
# Compare: validation/thermal_shock_fluka/compare_thermal_shock_fluka.py (snapshots at steps 50, 500).
name: thermal_shock_fluka
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-8
  steps: 500
materials:
  mercury: {eos: shock, rho0: 13540.0, c0: 1490.0, gamma0: 1.96, s: 2.047, viscosity: 0.0,
            specific_heat: 139.0}
particles:
  - {shape: box, min: [-0.05], max: [0.05], dx: 1.0e-4, offset: cell, h_factor: 1.3,
     material: mercury}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
  - heating
sources:
  # TRFLUKA 0 0 0, SFFLUKA 0.01, EFFLUKA 1.602e-10, NPFLUKA 1e12, DTFLUKA 1e-7
  - {type: fluka, file: data/thermal_shock_slab.bnn, primaries: 1.0e12, duration: 1.0e-7}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 50}

# The 2008 report's partly heated mercury cylinder (the "mercury jet" example): a free
# cylinder of mercury, radius 0.01 m, length 0.16 m, whose core is heated instantly
# (+200 K on the axis, 27,800 J/kg with c_v = 139 J/(kg K)). The sudden heat at constant
# volume raises the pressure by Gamma0 rho0 e (the thermal shock, 7.38e8 Pa on the axis),
# which then relaxes as a radial wave towards the free surface, where tension is limited
# to -1.5 bar (cavitation).
# Lattice: 12 particles across the diameter, dx = 0.02/12 = 1.6667e-3 m, h = 2.01 dx;
# cell-centred points inside the cylinder: 10,752 particles.
# Heated core: Gaussian in the distance from the axis, sigma = 0.25 R = 2.5e-3 m (a beam
# spot a quarter of the radius, as in the report's figures); over the whole length.
# Wave transit: R/c0 = 6.7 us = 34 steps; the default 200 steps (40 us) follow a few
# reverberations. SI units.
name: mercury_cylinder
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-7         # CFL 0.3 h / c0 = 0.3 * 3.35e-3 / 1490 = 6.7e-7
  steps: 200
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
  - {shape: cylinder, centre: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.16, dx: 1.6666667e-3, offset: cell, h_factor: 2.01, material: mercury,
     e: 0.0, heat_peak_e: 27800.0, heat_sigma: 2.5e-3, heat_centre: [0.0, 0.0, 0.08],
     heat_axis: [0.0, 0.0, 1.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 50}
    - {type: ensight, every: 50}

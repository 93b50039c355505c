# Benchmark: the 2008 report's partly heated free mercury cylinder (radius 0.01 m, length
# 0.16 m), as configs/mercury_cylinder_3d.yaml but sized by the lattice spacing and without
# output, so a run times the solver only. SI units.
# nxy particles across the diameter, 8 nxy layers along the axis, dx = 0.02 / nxy,
# h = 2.01 dx (about 230 neighbours), cell-centred lattice:
#   nxy = 12: dx = 1.6666667e-3 ->  10,560 particles
#   nxy = 20: dx = 1.0e-3       ->  ~50,000
#   nxy = 32: dx = 6.25e-4      -> ~208,000   (this file)
# e.g.  armando run bench/mercury_cylinder_3d.yaml --set particles.0.dx=1.0e-3 --steps 20
# Shock (Mie-Grueneisen) EOS of mercury with a -1.5 bar cavitation limit; Gaussian-heated core
# e0 = 27,800 J/kg on the axis (sigma 2.5 mm). dt = 2e-7 s fixed, as the issue asks: under the
# Courant limit 0.3 h / c0 (2.5e-7 s at nxy = 32), but from nxy = 32 on the run warns that it
# exceeds the force condition 0.25 sqrt(h / |a|) of the initial thermal-shock acceleration
# (1.5e-7 s at nxy = 32, 9e-8 s at nxy = 54): fine for timing a few steps, use time.dt: 0
# for physics at those sizes.
name: mercury_cylinder_3d
dimension: 3
kernel: cubic_spline
nnps: {type: linked_list, reorder_every: 20}
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 2.0e-7
  steps: 50
materials:
  mercury:
    eos: shock
    rho0: 13540.0
    c0: 1490.0
    gamma0: 1.96
    s: 2.047
    min_pressure: -1.5e5
    specific_heat: 139.0
particles:
  - {shape: cylinder, centre: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: 0.01,
     length: 0.16, dx: 6.25e-4, offset: cell, h_factor: 2.01, material: mercury,
     e: 0.0, heat_peak_e: 27800.0, heat_sigma: 2.5e-3, heat_centre: [0.0, 0.0, 0.08],
     heat_axis: [0.0, 0.0, 1.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
output:
  checkpoint: false
  writers: []

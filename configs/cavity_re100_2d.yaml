# Shear-driven cavity at Re = U L / nu = 100 (2D): a unit square of water-like fluid whose
# lid (y = L) slides at U = 1 m/s; ghost walls, no-slip, the lid a moving face of the box.
# Compare the centre-line profiles with Ghia, Ghia & Shin (1982):
#   python3 validation/cavity/compare_cavity.py OUT/cavity_re100_2d_LAST.csv --dx 0.025 (last snapshot)
# nu = mu/rho = 0.01 m^2/s; c0 = 10 m/s (Mach 0.1); background pressure 5 kPa through the
# energy term (b0 = 1, e = 5 J/kg: p = a1 mu + rho0 e) against the tensile instability in
# the vortex. 40 x 40 particles (dx = L/40); t = 20 L/U to a steady flow.
name: cavity_re100_2d
dimension: 2
kernel: cubic_spline
density: summation
integrator: leapfrog
time: {dt: 7.0e-4, end_time: 20.0}
materials:
  fluid: {eos: polynomial, rho0: 1000.0, a1: 1.0e5, b0: 1.0, viscosity: 10.0}
particles:
  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.025, h_factor: 1.3, material: fluid, e: 5.0}
terms:
  - {type: pressure}
  - {type: laminar_viscosity}
boundaries:
  - {type: ghost, shape: box, min: [0, 0], max: [1, 1], slip: no, moving_faces: [ymax],
     velocity: [1.0, 0]}
output:
  checkpoint: false
  writers: [{type: csv, every: 2000, fields: [position, velocity, kind]}]

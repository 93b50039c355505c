# Shear-driven cavity at Re = U L / nu = 100 (2D): a unit square of water-like fluid whose
# lid (y = L) slides at U = 1 m/s; ghost walls, no-slip, the lid a moving face of the box.
# Compare the centre-line profiles with Ghia, Ghia & Shin (1982):
#   python3 validation/cavity/compare_cavity.py OUT/cavity_re100_2d_LAST.csv --dx 0.025 (last snapshot)
# nu = mu/rho = 0.01 m^2/s; Tait EOS, c0 = 10 m/s (Mach 0.1), with a constant 5 kPa
# background pressure against the tensile instability in the vortex. (A background made of
# internal energy, p = a1 mu + rho0 e, does not stay put: the viscous heating near the lid
# raised e, and with it p, there, and the pressure work spread e over -17..26 J/kg by 5 L/U.)
# A short-range repulsive backstop (r0 = dx/4) keeps the particles that the flow carries into
# the corners from reaching a wall, where the mirrored push fades (grad W -> 0 at r -> 0).
# 40 x 40 particles (dx = L/40); t = 20 L/U to a steady flow.
name: cavity_re100_2d
dimension: 2
kernel: cubic_spline
density: summation
integrator: leapfrog
time: {dt: 7.0e-4, end_time: 20.0}
materials:
  fluid: {eos: tait, rho0: 1000.0, c0: 10.0, gamma: 7.0, background_pressure: 5000.0,
          viscosity: 10.0}
particles:
  - {shape: box, min: [0, 0], max: [1, 1], dx: 0.025, h_factor: 1.3, material: fluid}
terms:
  - {type: pressure}
  - {type: laminar_viscosity}
boundaries:
  - {type: ghost, shape: box, min: [0, 0], max: [1, 1], slip: no, moving_faces: [ymax],
     velocity: [1.0, 0]}
  - {type: repulsive, shape: box, min: [0, 0], max: [1, 1], D: 1.0, r0: 0.00625}
output:
  checkpoint: false
  writers: [{type: csv, every: 2000, fields: [position, velocity, kind]}]

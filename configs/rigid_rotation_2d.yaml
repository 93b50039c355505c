# Patch test: rigid rotation of a pressure-free disc (2D).
# A gas disc of radius 0.1 m (1,264 particles, dx 5 mm; configs/data/rotating_disc_2d.h5,
# written by validation/rigid_rotation/make_disc.py) at e = 0 (p = 0) rotates rigidly,
# v = omega z x r, omega 10 rad/s (rim speed 1 m/s). A rigid rotation has no strain: the
# artificial viscosity (on approaching pairs only; v_ij . r_ij = 0 here, > 0 later) must
# exert no force, so every particle keeps its velocity and coasts on its tangent:
# v(t) = omega z x (x(t) - v t), and the angular momentum stays constant to round-off.
# Compare: validation/rigid_rotation/compare_rigid_rotation.py.
# The Newtonian viscous stress is in the list but the gas is inviscid (viscosity 0): the
# suite's rigid_rotation_viscous case sets 1e-3 Pa s, and then the stress term, whose SPH
# strain rate of a rotation is not zero where the rim truncates the kernel, spins the rim
# down (a known issue, validation/README.md).
name: rigid_rotation_2d
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time: {dt: 1.0e-4, steps: 1000}       # t = 0.1 s, omega t = 1 rad
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0, viscosity: 0.0}
particles:
  - {shape: file, path: data/rotating_disc_2d.h5}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
  - {type: viscosity}
output:
  checkpoint: false
  writers: [{type: csv, every: 1000}]

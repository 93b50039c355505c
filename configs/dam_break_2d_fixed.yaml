# The 2D dam break of dam_break_2d_ghost.yaml with walls of fixed particles (DualSPHysics
# dynamic boundary): three layers below y = 0 and beside x = 0 and x = 1 m, on the fluid's
# lattice (dx = 0.005 m). Same water, scheme and output.
name: dam_break_2d_fixed
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 4.0e-5, end_time: 0.4}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 9.0e5}
particles:
  - {shape: box, min: [0, 0], max: [0.2, 0.4], dx: 0.005, h_factor: 1.3, material: water}
  - {shape: box, min: [-0.015, -0.015], max: [1.015, 0], dx: 0.005, h_factor: 1.3, material: water, kind: wall}
  - {shape: box, min: [-0.015, 0], max: [0, 0.6], dx: 0.005, h_factor: 1.3, material: water, kind: wall}
  - {shape: box, min: [1.0, 0], max: [1.015, 0.6], dx: 0.005, h_factor: 1.3, material: water, kind: wall}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: fixed_particles}
output:
  checkpoint: false
  writers: [{type: csv, every: 250, fields: [position, velocity, kind]}]

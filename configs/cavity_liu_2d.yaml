# The shear-driven cavity of Liu & Liu (2003, sec. 4.6): a 1 mm square of water (rho 1000,
# mu 1e-3 Pa s) under a lid at 1e-3 m/s, Re = 1; 40 x 40 particles (dx = 2.5e-5 m), ghost
# no-slip walls, the book's c0 = 0.01 m/s (p = c0^2 (rho - rho0)), dt = 5e-5 s, 3000 steps
# (the book's run, to a steady flow).
name: cavity_liu_2d
dimension: 2
kernel: cubic_spline
density: summation
integrator: leapfrog
time: {dt: 5.0e-5, steps: 3000}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 0.1, viscosity: 1.0e-3}
particles:
  - {shape: box, min: [0, 0], max: [1.0e-3, 1.0e-3], dx: 2.5e-5, h_factor: 1.0, material: water}
terms:
  - {type: pressure}
  - {type: laminar_viscosity}
boundaries:
  - {type: ghost, shape: box, min: [0, 0], max: [1.0e-3, 1.0e-3], slip: no,
     moving_faces: [ymax], velocity: [1.0e-3, 0]}
output:
  checkpoint: false
  writers: [{type: csv, every: 500, fields: [position, velocity, kind]}]

# A mesh region with a setup that needs every particle (tests/mpi/tests.cmake,
# mpi_setup_mesh_ghost_ranks): the test mesh disc_r1 (gmsh, radius 1; its path is set by the
# test) scaled to a 10 cm water disc at dx = 1 cm (~300 particles) resting on the floor of a
# ghost-walled tank whose density is regularised before the run (regularise: mass), so every
# rank sprays the whole mesh and keeps its share after the first cut.
name: mesh_disc_ghost
dimension: 2
kernel: cubic_spline
density: continuity
integrator: leapfrog
time: {dt: 3.0e-5, steps: 10}
materials:
  water: {eos: polynomial, rho0: 1000.0, a1: 9.0e5}
particles:
  - {shape: mesh, path: MESH, scale: 0.1, dx: 0.01, h_factor: 1.3, material: water}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: ghost, shape: box, min: [-0.12, -0.12], max: [0.12, 0.3], open: [ymax], slip: no,
     gravity: [0, -9.81], regularise: mass}
output:
  checkpoint: true
  writers: []

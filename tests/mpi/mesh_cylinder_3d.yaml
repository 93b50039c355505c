# A mesh region under mpirun (tests/mpi/tests.cmake, mpi_setup_mesh_ranks): the test mesh
# cylinder_d2_l8 (gmsh, radius 1 cm, 8 cm long; its path is set by the test) sprayed at
# dx = 2 mm (3,090 particles), mercury heated along a line across it. Each rank locates the
# lattice points of its own planes only.
name: mesh_cylinder
dimension: 3
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time: {dt: 2.0e-7, steps: 10}
materials:
  mercury: {eos: shock, rho0: 13540.0, c0: 1490.0, gamma0: 1.96, s: 2.047,
            min_pressure: -1.5e5, specific_heat: 139.0}
particles:
  - {shape: mesh, path: MESH, scale: 0.01, dx: 2.0e-3, h_factor: 2.01, material: mercury,
     heat_peak_e: 27800.0, heat_sigma: 2.5e-3, heat_centre: [0.0, 0.0, 0.04],
     heat_axis: [1.0, 0.0, 0.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 1.0}
output:
  checkpoint: true
  writers: []

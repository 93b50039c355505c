# Drop impact (2D): a water drop of radius 0.05 m hits a pool 0.1 m deep at 3 m/s and throws
# up a crown of two sheets, then a crater that the pool closes again.
# Tait water (B = rho0 c0^2 / 7, c0 = 40 m/s: 10x the impact speed, so density stays within
# ~1 %) with Fourtakas et al. (2019) density diffusion, which keeps the impact's pressure
# field smooth; ghost (mirror) walls, free slip, in an open tank 0.6 m wide, and a short-range
# repulsive backstop for the splash's thin tips (as in dam_break_2d_ghost.yaml).
# The water-hammer pressure rho c0 u = 1.2e5 Pa at first contact falls to the stagnation
# value rho u^2 / 2 = 4.5e3 Pa within a few acoustic times of the drop (R/c0 = 1.25 ms).
# dx = 0.003 m: 6,600 pool + 873 drop particles; h = 1.3 dx; dt = 2.0e-5 s (Courant
# (c0 + 3 m/s) dt / h = 0.22, inside the CFL limit at the impact); 10000 steps to t = 0.2 s,
# a snapshot every 0.02 s. SI units.
name: drop_impact_2d
dimension: 2
kernel: cubic_spline
density: {type: continuity, diffusion: fourtakas, delta: 0.1}
integrator: leapfrog
time: {dt: 2.0e-5, steps: 10000}
materials:
  water: {eos: tait, rho0: 1000.0, c0: 40.0, gamma: 7}
particles:
  - {shape: box, min: [0, 0], max: [0.6, 0.099], dx: 0.003, h_factor: 1.3, material: water}
  # The drop starts one spacing above the pool's surface, already at its impact speed.
  - {shape: sphere, centre: [0.3, 0.153], radius: 0.05, dx: 0.003, h_factor: 1.3,
     material: water, v: [0, -3.0]}
terms:
  - {type: pressure}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.0}
  - {type: gravity}
boundaries:
  - {type: ghost, shape: box, min: [0, 0], max: [0.6, 0.6], open: [ymax], gravity: [0, -9.81]}
  - {type: repulsive, shape: box, min: [0, 0], max: [0.6, 0.6], open: [ymax], D: 5.0, r0: 0.0015}
output:
  checkpoint: false
  writers: [{type: hdf5, every: 1000, fields: [position, velocity, p, kind]}]
  statistics: {every: 100}

# Patch test: a uniform lattice at rest stays at rest (2D).
# Ideal gas at uniform rho 1, e 1 (p = 0.4, c = 0.748) fills a closed box of free-slip ghost
# (mirror) walls; no gravity. The mirror images continue the lattice across every wall, so
# each particle's neighbourhood is symmetric and every pair force cancels: the velocities
# must stay at round-off and the density at its initial value. A scheme whose forces do not
# vanish on a uniform state (a kernel gradient that is not odd, a wall that does not mirror
# the lattice) fails at once. Compare: validation/lattice_rest/compare_lattice_rest.py.
# 20 x 20 particles, 1,000 steps (1.3 sound crossings); the full suite variant sets
# dx = 0.0025 (1,600 particles).
name: lattice_rest_2d
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time: {dt: 1.0e-4, steps: 1000}      # CFL 0.3 h/c = 2.6e-3 at dx 0.005; t = 0.1
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [0.0, 0.0], max: [0.1, 0.1], dx: 0.005, h_factor: 1.3, rho: 1.0, e: 1.0}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
boundaries:
  # reach 2: the ghosts fill the whole kernel support of every particle next to a wall
  - {type: ghost, shape: box, min: [0.0, 0.0], max: [0.1, 0.1], reach: 2}
output:
  checkpoint: false
  writers: [{type: csv, every: 1000}]

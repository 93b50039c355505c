# 1D shock tube of Liu & Liu (2003, §4.6), the book code's own test:
# 400 gas particles on [-0.6, 0.6]; 320 at x < 0 (rho 1, p 1, e 2.5, dx 0.001875) and
# 80 at x > 0 (rho 0.25, p 0.1795, e 1.795, dx 0.0075); equal masses 0.001875;
# h = 0.015; ideal gas gamma 1.4; dt 0.005, 40 steps to t = 0.2.
# Compare with validation/sod/compare_sod.py (exact Riemann solution, window -0.4..0.4).
#
# Two choices differ from the book's code (measured in validation/README.md, "sod"):
# 1. The tube is closed: 32 + 8 fixed wall particles continue each end with the end state
#    over 4h (the wall's own kernel support plus that of the gas beside it). With free ends
#    the gas expands into vacuum from x = -0.6; that rarefaction is no part of the Riemann
#    problem, yet its head reaches x = -0.363 at t = 0.2, inside the error window, and it
#    made 40 % of the book's 1.6e-2 error; the vacuum front (2c/(gamma-1) = 5.9) also
#    outruns h in one step of 0.005 (the run stops with a CFL violation). No signal from
#    the walls reaches the window before t = 0.2.
# 2. Signal-velocity viscosity (Monaghan 1997) instead of the Monaghan (1992) form: with
#    h = 8 dx on the dense side, mu_ij ~ h w_ij / r_ij over-damps close pairs up to 8x and
#    its viscous time-step limit falls below 0.005 (alpha = beta = 1.2, or beta = 2, blow
#    up); the signal-velocity form scales with the approach speed only and stays stable for
#    alpha 0.8-1.2, beta 1-3. Price's (2008) artificial conductivity (alpha_u) smears the
#    contact in this summation-density setup and raises the error (1.23e-2 at alpha_u = 1),
#    so it is off.
# Mean |rho - rho_exact| on -0.4 <= x <= 0.4: 1.08e-2 at dt 0.005, 1.03e-2 at 0.0025,
# 1.00e-2 at 0.00125 (book code: 1.6e-2; this file with the book's free ends: 1.64e-2).
name: sod
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: summation
smoothing: constant
integrator: leapfrog
time:
  dt: 0.005
  steps: 40
materials:
  gas: {eos: ideal_gas, gamma: 1.4, rho0: 1.0}
particles:
  - {shape: box, min: [-0.6], max: [-0.0009], dx: 0.001875, offset: node, rho: 1.0, e: 2.5, h: 0.015}
  - {shape: box, min: [0.0075], max: [0.604], dx: 0.0075, offset: node, rho: 0.25, e: 1.795, h: 0.015}
  # closed ends: x = -0.66 .. -0.601875 and 0.6075 .. 0.66
  - {shape: box, kind: wall, min: [-0.66], max: [-0.6009], dx: 0.001875, offset: node, rho: 1.0, e: 2.5, h: 0.015}
  - {shape: box, kind: wall, min: [0.6075], max: [0.664], dx: 0.0075, offset: node, rho: 0.25, e: 1.795, h: 0.015}
terms:
  - {type: pressure, form: squares}
  - {type: signal_viscosity, alpha: 1.0, beta: 2.0, alpha_u: 0.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 40}

# Planar thermal shock in mercury (1D), validation/thermal_shock/compare_thermal_shock.py.
# A Gaussian deposit of specific energy, peak 27,800 J/kg (+200 K at c_v = 139, the 2008
# report's mercury-jet heating), sigma = 1 mm, is put in instantly at x = 0 in mercury at rest
# at rho0. Heated at constant volume it holds p = Gamma0 rho0 e (7.38e8 Pa at the peak), which
# splits into two pulses of half that amplitude running out at the sound speed (plus the
# nonlinear advance of a 3.7e8 Pa wave, ~70 m/s), each carrying u = p/(rho c).
# Resolution: dx = 0.05 mm, sigma = 20 dx, h = 1.4 dx. Column -30..30 mm (1,200 particles):
# at 10 us the pulses are at +-15.6 mm, the free ends far (the ends hold p = 0 and cold
# mercury: nothing moves there until a pulse arrives, ~18 us).
# h = 1.4 dx: on a 1D lattice the cubic spline's discrete gradient carries a lattice factor
# that changes the wave speed by +1.4 % at h = 1.3 dx and -3.5 % at 1.6 dx (measured with a
# 2 K pulse, validation/README.md); at 1.4 dx it is within 0.05 %.
# Artificial viscosity alpha 0.1, beta 0.2: the pulse is a smooth compression that steepens
# into a shock only after ~22 us (sigma / (2 s u_p e^-1/2)); alpha 1, beta 2 damps it by 4 %
# (5 us) and 9 % (10 us), which is numerics, not physics.
# Continuity density (no free-surface deficiency at the ends), leap-frog; a fixed step so
# that the snapshots fall on 5 and 10 us (the CFL step, time.dt: 0, gives the same result to
# the plot's precision). SI units.
name: thermal_shock_1d
dimension: 1
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 1.0e-8         # CFL: 0.3 h / (c + |v|) = 0.3 * 7e-5 / 1563 = 1.3e-8 s
  steps: 1000        # t = 10 us; snapshots at 5 us (step 500) and 10 us
materials:
  mercury:
    eos: shock
    rho0: 13540.0
    c0: 1490.0
    gamma0: 1.96
    s: 2.047
    specific_heat: 139.0
particles:
  - {shape: box, min: [-0.03], max: [0.03], dx: 5.0e-5, offset: cell, h_factor: 1.4,
     material: mercury, e: 0.0, heat_peak_e: 27800.0, heat_sigma: 1.0e-3, heat_centre: [0.0]}
terms:
  - {type: pressure, form: squares}
  - {type: artificial_viscosity, alpha: 0.1, beta: 0.2}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 500}

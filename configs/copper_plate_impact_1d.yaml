# Symmetric plate impact, copper on copper (1D, uniaxial strain), at 190 m/s (the Taylor
# bar's speed). The shock EOS gives the Hugoniot: u_p = 95 m/s, U_s = c0 + s u_p = 4.08 km/s,
# p = rho0 U_s u_p = 3.5 GPa behind the shock. The Johnson-Cook strength yields the copper
# at the Hugoniot elastic limit (sigma_x = (K/(2G) + 2/3) Y = 0.19 GPa for Y = A = 90 MPa)
# and adds Y ~ 2/3 of the deviator to the longitudinal stress; the plastic work heats it.
# The flyer (left, 2 mm) and the target (right, 6 mm) are free at their outer faces.
# Material: docs/solids.md (copper). SI units.
name: copper_plate_impact_1d
dimension: 1
density: continuity
integrator: leapfrog
time:
  dt: 0.0
  end_time: 1.0e-6
materials:
  copper:
    eos: shock
    rho0: 8930.0
    c0: 3940.0
    gamma0: 2.02
    s: 1.489
    specific_heat: 383.0
    strength: {type: johnson_cook, shear_modulus: 47.7e9, A: 90.0e6, B: 292.0e6, n: 0.31,
               C: 0.025, m: 1.09, reference_strain_rate: 1.0, T_melt: 1356.0, T_ref: 293.15}
particles:
  - {shape: box, min: [-0.002], max: [0.0], dx: 1.0e-5, h_factor: 1.4, material: copper,
     v: [190.0]}
  - {shape: box, min: [0.0], max: [0.006], dx: 1.0e-5, h_factor: 1.4, material: copper}
terms:
  - {type: stress}
  - {type: artificial_viscosity, alpha: 1.0, beta: 2.0}
output:
  checkpoint: false
  writers:
    - {type: csv, every: 100}

# The total-Lagrangian oscillating plate at 20 particles across (dx 1 mm, 21 rows on the
# faces y = +-0.0105 m, the clamp's 4 fixed rows 0.0105-0.0145 m and -0.054..-0.05 m, as the
# 20-across run of validation/plate/README.md), from configs/oscillating_plate_tlsph_2d.yaml.
name: oscillating_plate_tlsph_20
dimension: 2
kernel: cubic_spline
nnps: linked_list
density: continuity
smoothing: constant
integrator: leapfrog
time:
  dt: 1.25e-6        # half the 10-across step (leap-frog: 2.5e-6 s holds there, 5e-6 s grows)
  steps: 1120000     # 1.4 s = 5.5 thin-plate periods
materials:
  plate:
    eos: polynomial
    rho0: 1000.0
    a1: 3.25e6         # bulk modulus K
    strength: {type: elastic, shear_modulus: 7.15e5}
particles:
  - {shape: box, min: [0.0, -0.0105], max: [0.2, 0.0105], dx: 0.001, h_factor: 1.2, material: plate,
     v: [0.0, 0.570088],
     v_profile_s: [0.000, 0.010, 0.020, 0.030, 0.040, 0.050, 0.060, 0.070, 0.080, 0.090, 0.100,
                   0.110, 0.120, 0.130, 0.140, 0.150, 0.160, 0.170, 0.180, 0.190, 0.200],
     v_profile_f: [0.000000, 0.004294, 0.016773, 0.036833, 0.063871, 0.097286, 0.136483,
                   0.180875, 0.229884, 0.282949, 0.339523, 0.399084, 0.461135, 0.525209,
                   0.590876, 0.657747, 0.725478, 0.793774, 0.862400, 0.931178, 1.000000]}
  # The plate inside the clamp (at rest), and the clamp: 4 fixed rows above, below, behind.
  - {shape: box, min: [-0.05, -0.0105], max: [0.0, 0.0105], dx: 0.001, h_factor: 1.2,
     material: plate}
  - {shape: box, min: [-0.054, 0.0105], max: [0.0, 0.0145], dx: 0.001, h_factor: 1.2,
     material: plate, kind: wall}
  - {shape: box, min: [-0.054, -0.0145], max: [0.0, -0.0105], dx: 0.001, h_factor: 1.2,
     material: plate, kind: wall}
  - {shape: box, min: [-0.054, -0.0105], max: [-0.05, 0.0105], dx: 0.001, h_factor: 1.2,
     material: plate, kind: wall}
terms:
  - {type: total_lagrangian}
output:
  checkpoint: true
  checkpoint_every: 80000
  statistics: {every: 25}
  probes:
    - {name: root, type: point, at: [0.05, 0.0], every: 50}
  writers:
    - {type: csv, every: 1120000}

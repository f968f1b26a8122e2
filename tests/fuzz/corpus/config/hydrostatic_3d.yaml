# Still water in a 3D tank: the hydrostatic test in 3D (same checks as hydrostatic_2d).
# Reference: exact hydrostatics, tests/data/hydrostatic_exact_pressure_profile_H1m.csv (rescaled).
version: 1
case: hydrostatic_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [0.0, 0.0, 0.0]
      max: [0.3, 0.3, 0.4]
walls:
  - tank: { min: [0.0, 0.0, 0.0], max: [0.3, 0.3, 0.5], open_top: true }
domain:
  min: [-0.1, -0.1, -0.1]
  max: [0.4, 0.4, 0.6]
resolution:
  d0: 0.025
  h_over_d0: 1.3
  kernel: wendland_c2
simulate:
  end_time: 5.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.5

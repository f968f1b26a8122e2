# 2D dam break: a water column 1 m wide and 2 m high (n^2 = 2) collapsing in a tank 4 m long.
# Validates: free-surface kinematics and wall treatment of the ISPH core — the surge front
# (furthest fluid particle) against Koshizuka & Oka (1996) and Martin & Moyce (1952), n^2 = 2,
# in the dimensionless time T = t sqrt(2 g / a), a = 1 m; beta fixed before looking (0.8, the
# paper's value). Reference data: tests/data/ (each file cites its source).
version: 1
case: dam_break_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 2.0]
walls:
  - tank: { min: [0.0, 0.0], max: [4.0, 3.0], open_top: true }
domain:
  min: [-0.2, -0.2]
  max: [4.2, 4.0]
resolution:
  d0: 0.02
  h_over_d0: 1.5
  kernel: wendland_c2
simulate:
  # T = t sqrt(2g/a) = 3.0, the validation window; run longer, the splash up the right wall
  # leaves the domain's top at t = 0.99 s (VALIDATION.md).
  end_time: 0.68
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  turbulence: sps
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
post:
  # The forces on the tank's walls, filtered as the paper filters flume-scale forces (15 Hz per
  # pass); no girder here, so no design comparison or verdict.
  cutoff_hz: 15
  order: 4
output:
  frame_interval: 0.02
  gauges:
    - { name: p_right_wall, kind: pressure, at: [3.99, 0.16] }
    - { name: level_x3, kind: level, at: [3.0, 0.0] }

version: 1
case: dam_break_2d
description: "Martin & Moyce dam break, 2D"
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 2.0]
walls:
  - tank: { min: [0, 0], max: [4, 3], open_top: true }
resolution:
  d0: 0.02
  kernel: wendland_c2
simulate:
  end_time: 1.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  free_surface: { rule: divergence }
  time_step: { cfl: 0.25, max: 0.005 }
output:
  frame_interval: 0.05
  gauges:
    - { name: p_bottom, kind: pressure, at: [3.99, 0.01] }
    - { name: h_wall, kind: level, at: [3.9, 0.0] }

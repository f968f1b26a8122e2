# Still water in a 2D tank: the hydrostatic test of the ISPH core.
# Validates: the pressure Poisson equation (paper eq. 4) with the virtual-marker Neumann
# condition (eq. 16) at rest — p = rho g (H - z), the force on the walls equal to the weight of
# the water, no drift or spurious motion over 10^4 steps.
# Reference: exact hydrostatics, tests/data/hydrostatic_exact_pressure_profile_H1m.csv.
# H/d0 = 40 (the core issue's resolution requirement).
version: 1
case: hydrostatic_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 1.0]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.3], open_top: true }
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.5]
resolution:
  d0: 0.025
  h_over_d0: 1.5
  kernel: wendland_c2
simulate:
  end_time: 20.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 1.0
  gauges:
    - { name: p_bottom, kind: pressure, at: [0.5, 0.0125] }
    - { name: level, kind: level, at: [0.5, 0.0] }

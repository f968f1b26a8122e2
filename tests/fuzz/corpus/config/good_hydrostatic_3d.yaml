version: 1
case: hydrostatic-tank-3d
dimension: 3
fluid:
  regions:
    - min: [0.0, 0.0, 0.0]
      max: [1.0, 1.0, 0.5]
walls:
  - tank:
      min: [0.0, 0.0, 0.0]
      max: [1.0, 1.0, 1.0]
resolution:
  d0: 0.025
  h_over_d0: 2.0
  kernel: cubic_spline
simulate:
  end_time: 2.0
  boundary: dummy
  solver: { tolerance: 1.0e-8, max_iterations: 500 }
  blow_up: { max_density_error: 0.1 }

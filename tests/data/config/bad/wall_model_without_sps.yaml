version: 1
case: bad
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 1.0]
walls:
  - tank: { min: [0, 0], max: [2, 2] }
resolution:
  d0: 0.02
simulate:
  end_time: 1.0
  wall_model: log_law

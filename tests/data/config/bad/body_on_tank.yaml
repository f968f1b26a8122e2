version: 1
case: body_on_tank
dimension: 2
fluid:
  regions:
    - { min: [0.0, 0.0], max: [1.0, 0.5] }
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.0] }
    body: { density: 500.0 }
resolution:
  d0: 0.05
simulate:
  end_time: 0.1

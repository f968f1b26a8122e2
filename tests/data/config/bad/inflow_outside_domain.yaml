version: 1
case: bad
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.2]
walls:
  - box: { min: [-0.2, -0.1], max: [2, 0] }
domain: { min: [-0.1, -0.2], max: [1.5, 1.0] }
resolution:
  d0: 0.02
simulate:
  end_time: 1.0
inflow:
  min: [-0.3, 0.0]
  max: [0.2, 0.4]
  depth: 0.2
  velocity: 0.5

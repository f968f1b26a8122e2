version: 1
case: periodic_channel
dimension: 2
fluid:
  viscosity: 1.0e-3
  gravity: 0.0
  body_force: [0.01, 0.0]
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.5]
      velocity: [0.1, 0.0]
walls:
  - plane: { point: [0.0, 0.0], normal: [0.0, 2.0] }
  - plane: { point: [0.0, 0.5], normal: [0.0, -1.0] }
domain:
  periodic: [x]
  min: [0.0, -0.1]
  max: [1.0, 0.6]
resolution:
  d0: 0.01
simulate:
  end_time: 5.0
  time_step: { fixed: 0.001 }

version: 1
case: body_box_without_density
dimension: 2
fluid:
  regions:
    - { min: [0.0, 0.0], max: [1.0, 0.5], carve: true }
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.0] }
  - box: { min: [0.4, 0.3], max: [0.6, 0.4] }
    body:
      supports:
        - { stopper: { at: [0.6, 0.35], facing: 2 } }
resolution:
  d0: 0.05
simulate:
  end_time: 0.1

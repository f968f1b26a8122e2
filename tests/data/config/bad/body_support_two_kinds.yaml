version: 1
case: body_support_two_kinds
dimension: 2
fluid:
  regions:
    - { min: [0.0, 0.0], max: [1.0, 0.5], carve: true }
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.0] }
  - box: { min: [0.4, 0.3], max: [0.6, 0.4] }
    body:
      density: 500.0
      supports:
        - anchor: { at: [0.5, 0.35], capacity: 100.0 }
          ground: { height: 0.0, mu: 0.5 }
resolution:
  d0: 0.05
simulate:
  end_time: 0.1

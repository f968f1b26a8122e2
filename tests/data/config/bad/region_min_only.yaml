version: 1
case: region_min_only
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

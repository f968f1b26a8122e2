version: 1
case: bad
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 1.0]
walls:
  - tank: { min: [0, 0], max: [2, 2] }
  - name: girder
    box: { min: [0.5, 1.2], max: [0.9, 1.4] }
resolution:
  d0: 0.02
simulate:
  end_time: 1.0
post:
  cutoff_hz: 15.0
  body: girdr

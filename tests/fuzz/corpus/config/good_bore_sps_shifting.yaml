version: 1
case: bore_on_girder
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [2.0, 0.6]
walls:
  - tank: { min: [0.0, 0.0], max: [8.0, 1.5], open_top: false }
  - box: { min: [5.0, 0.8], max: [5.4, 1.0] }
resolution:
  d0: 0.01
simulate:
  end_time: 3.0
  alpha_tau: 0.05
  turbulence: sps
  smagorinsky: 0.15
  free_surface: { rule: density }
  shifting: { coefficient: 0.5 }

# A 2D flume with a girder, for the post and report stages: only its post section is used
# (tests/post_stage.rs writes the simulate stage's files itself).
version: 1
case: post_girder_2d
dimension: 2
fluid:
  regions:
    - { min: [0.0, 0.0], max: [1.0, 0.3] }
walls:
  - tank: { min: [0, 0], max: [4, 1] }
  - name: girder
    box: { min: [2.0, 0.35], max: [2.2, 0.4] }
resolution:
  d0: 0.01
simulate:
  end_time: 2.0
output:
  gauges:
    - { name: u_up, kind: velocity, at: [1.5, 0.1] }
    - { name: h_up, kind: level, at: [1.5, 0.0] }
post:
  cutoff_hz: 15          # per pass (-6 dB after forward-backward filtering)
  order: 4
  body: girder
  design: { width: 0.2, depth: 0.05, velocity_gauge: u_up }
  supports:
    friction: 0.6
    anchor_capacity: 100   # N/m
    density: 2500          # kg/m3, with the cross-section area: W = 2500 g 0.01 = 245.25 N/m
    area: 0.01
    weight_arm: 0.1
    centre_height: 0.025

# The surge wash-out in 3D (issue 6; paper §5.2, whose model is 12.2 m deep): the 2D case
# (surge_washout_2d.yaml, whose README comment gives the scenario) extruded across the channel.
# The real-size girder segment (geometry/girder_real_segment_mm.stl, 12.2 m long along y) spans
# the channel between two side walls at y = +-6.25 m, as the paper's 12.2 m deep model does; it
# rests on four bearings (its two bearing lines of the 2D case at both ends); off them it
# falls onto the bed or meets a side wall, a `contact` support (mu = 0.6). The 15 m storage
# at 10 m/s is fed by the inflow 50 m from the left corner across the whole width (its buffer
# 3 m long here, the two kernel supports it needs at d0 = 0.5).
# Coarse: d0 = 0.5 (the girder 3 particles tall, its webs and deck thinner than d0: `check`
# warns); the bed is 2 m thick so that it holds the kernel support's three layers, the side walls
# 2 m thick so that their outer faces lie on the lattice too. Finer runs:
# `--set resolution.d0=0.25` (about 8x the particles). Results in VALIDATION.md.
version: 1
case: surge_washout_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [48.0, -6.25, 0.0]
      max: [60.0, 6.25, 15.0]
      velocity: [10.0, 0.0, 0.0]
walls:
  - name: bed
    box: { min: [47.0, -8.25, -2.0], max: [125.0, 8.25, 0.0] }
  - name: side_left
    box: { min: [47.0, -8.25, 0.0], max: [125.0, -6.25, 20.0] }
  - name: side_right
    box: { min: [47.0, 6.25, 0.0], max: [125.0, 8.25, 20.0] }
  - name: girder
    mesh:
      file: ../geometry/girder_real_segment_mm.stl
      units: mm
      translate: [80.0, 0.0, 10.0]
    body:
      density: 2500.0
      supports:
        - { name: upstream_left, bearing: { at: [76.85, -5.5, 10.0], mu: 0.6, seat_half_length: 0.75 } }
        - { name: upstream_right, bearing: { at: [76.85, 5.5, 10.0], mu: 0.6, seat_half_length: 0.75 } }
        - { name: downstream_left, bearing: { at: [83.15, -5.5, 10.0], mu: 0.6, seat_half_length: 0.75 } }
        - { name: downstream_right, bearing: { at: [83.15, 5.5, 10.0], mu: 0.6, seat_half_length: 0.75 } }
        - { name: bed, contact: { with: [bed, side_left, side_right], mu: 0.6 } }
domain:
  min: [46.0, -9.0, -3.0]
  max: [126.0, 9.0, 40.0]
resolution:
  d0: 0.5
inflow:
  min: [47.0, -6.25, 0.0]
  max: [50.0, 6.25, 30.0]
  depth: 15.0
  velocity: 10.0
outflow:
  x: 120.0
simulate:
  end_time: 3.5
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.25
  probe_interval: 0.01
  gauges:
    - { name: level_x70, kind: level, at: [70.0, 0.0, 0.0] }
    - { name: u_x70, kind: velocity, at: [70.0, 0.0, 5.0] }
post:
  cutoff_hz: 1.6
  order: 4
  body: girder
  design: { width: 8.6, depth: 1.6, span: 12.2, velocity_gauge: u_x70 }

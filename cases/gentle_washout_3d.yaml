# The gentle-stream wash-out in 3D (issue 6; paper §5.2, whose model is 12.2 m deep):
# gentle_washout_2d.yaml (whose comment gives the scenario) extruded across the channel, as
# surge_washout_3d.yaml extrudes the surge. It differs from the surge as the paper's does, by
# the inflow section 30 m from the storage's left corner instead of 50 m, so that 30 m of the
# released storage (here x = 28 to 60 m, 15 m deep at 10 m/s) runs ahead of the imposed stream;
# the bed, the side walls and the domain start 20 m further upstream with it; and by the
# outflow (below).
# The real-size girder segment (geometry/girder_real_segment_mm.stl, 12.2 m along y) spans the
# channel between side walls at y = +-6.25 m on four bearings, as in the surge (and, off them,
# the bed and the side walls as a `contact` support).
# Coarse: d0 = 0.5 (the girder 3 particles tall, its webs and deck thinner than d0: `check`
# warns). Finer runs: `--set resolution.d0=0.25` (about 8x the particles). Results in
# VALIDATION.md.
# Outflow at x = 100 m (the surge's is at 120 m): the released storage's tip runs over the dry
# bed at 31-35 m/s one lattice layer thick, and near x = 107 m at t = 1.90 s it threw particles
# sideways at 70-83 m/s and the run blew up (at 1.90 s and 2.11 s in two runs); deleted at
# 100 m, 15.7 m downstream of the girder's lee face, it never gets there (VALIDATION.md).
version: 1
case: gentle_washout_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [28.0, -6.25, 0.0]
      max: [60.0, 6.25, 15.0]
      velocity: [10.0, 0.0, 0.0]
walls:
  - name: bed
    box: { min: [27.0, -8.25, -2.0], max: [125.0, 8.25, 0.0] }
  - name: side_left
    box: { min: [27.0, -8.25, 0.0], max: [125.0, -6.25, 20.0] }
  - name: side_right
    box: { min: [27.0, 6.25, 0.0], max: [125.0, 8.25, 20.0] }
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
  min: [26.0, -9.0, -3.0]
  max: [126.0, 9.0, 40.0]
resolution:
  d0: 0.5
inflow:
  min: [27.0, -6.25, 0.0]
  max: [30.0, 6.25, 30.0]
  depth: 15.0
  velocity: 10.0
outflow:
  x: 100.0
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

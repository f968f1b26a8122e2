# A dam-break bore on the paper's rectangular model girder (paper §4, Table 1, Figs. 3–6).
# The paper's flume is not published; ours (documented in VALIDATION.md): a 4.5 m flume with
# a dry bed, a 1.0 m × 0.40 m reservoir released at t = 0, and the 0.10 × 0.05 m girder
# (geometry/girder_rect_model.stl) with its centre 1.0 m downstream of the gate and its
# underside 0.03 m above the bed. Ritter's solution there: the front passes at 0.25 s, then
# the flow deepens through the girder's height (h = 0.03 m at t ≈ 0.45 s, 0.08 m at 0.85 s)
# at u = 2.8 … 2.1 m/s, the paper's 2.20 m/s. A velocity probe 0.20 m upstream of the girder
# at half its underside's height, a water-level gauge beside it.
# d₀ = 0.005 m, the paper's (20 × 10 particles across the girder, 16 000 fluid particles).
# Forces: forces.csv, body `girder` (Fx horizontal, Fz lift, My).
version: 1
case: bore_girder_rect_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [1.0, 0.4] }
walls:
  - name: flume
    tank: { min: [0.0, 0.0], max: [4.5, 0.7], open_top: true }
  - name: girder
    mesh:
      file: ../geometry/girder_rect_model.stl
      translate: [2.0, 0.0, 0.03]
domain:
  min: [-0.1, -0.1]
  max: [4.6, 2.0]
resolution:
  d0: 0.005
simulate:
  end_time: 1.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  turbulence: sps
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
post:
  # The paper's treatment (§4.2): 15 Hz low-pass, per pass, forward and backward.
  cutoff_hz: 15
  order: 4
  body: girder
  design: { width: 0.10, depth: 0.05, velocity_gauge: probe }
output:
  frame_interval: 0.02
  gauges:
    - { name: probe, kind: velocity, at: [1.8, 0.015] }
    - { name: level, kind: level, at: [1.8, 0.0] }

# The 3D variant of bore_girder_rect_2d.yaml (issue 5): the same flume, 0.10 m wide, the
# rectangular model girder (geometry/girder_rect_model.stl, 0.10 m deep) spanning it between
# the side walls. Coarse by default (d₀ = 0.02 m: 5 particles across the width, 5 × 2.5 across
# the girder) so that it runs in minutes here; for a resolved run use --set resolution.d0=0.005
# (~10⁶ particles, hours).
# Forces: forces.csv, body `girder` (Fx, Fy, Fz, Mx, My, Mz).
version: 1
case: bore_girder_rect_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, -0.05, 0.0], max: [1.0, 0.05, 0.4] }
walls:
  - name: flume
    tank: { min: [0.0, -0.05, 0.0], max: [4.5, 0.05, 0.7], open_top: true }
  - name: girder
    mesh:
      file: ../geometry/girder_rect_model.stl
      translate: [2.0, 0.0, 0.03]
domain:
  min: [-0.1, -0.15, -0.1]
  max: [4.6, 0.15, 1.0]
resolution:
  d0: 0.02
simulate:
  end_time: 0.75
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  turbulence: sps
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
post:
  cutoff_hz: 15
  order: 4
  body: girder
  design: { width: 0.10, depth: 0.05, velocity_gauge: probe, span: 0.10 }
output:
  frame_interval: 0.05
  gauges:
    - { name: probe, kind: velocity, at: [1.8, 0.0, 0.015] }
    - { name: level, kind: level, at: [1.8, 0.0, 0.0] }

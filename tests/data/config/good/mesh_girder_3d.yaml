version: 1
case: mesh_girder_3d
dimension: 3
fluid:
  regions:
    - min: [0.0, -0.06, 0.0]
      max: [0.3, 0.06, 0.05]
walls:
  - tank: { min: [0.0, -0.06, 0.0], max: [0.3, 0.06, 0.2] }
  - mesh:
      file: ../../../../geometry/girder_real_segment_mm.stl
      units: mm
      scale: 0.01
      density: 2400
      rotate_deg: [0, 0, 0]
      translate: [0.15, 0.0, 0.08]
resolution:
  d0: 0.01
simulate:
  end_time: 1.0

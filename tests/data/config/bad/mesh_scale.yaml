version: 1
case: mesh_scale
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.2]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }
  - mesh:
      file: ../../../../geometry/girder_trapezoid_model.stl
      scale: -1
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

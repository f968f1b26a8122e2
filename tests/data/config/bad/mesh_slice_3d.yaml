version: 1
case: mesh_slice_3d
dimension: 3
fluid:
  regions:
    - min: [0.0, -0.06, 0.0]
      max: [0.3, 0.06, 0.05]
walls:
  - tank: { min: [0.0, -0.06, 0.0], max: [0.3, 0.06, 0.2] }
  - mesh:
      file: ../../../../geometry/girder_trapezoid_model.stl
      slice_y: 0.0
domain:
  periodic: [y]
resolution:
  d0: 0.01
simulate:
  end_time: 1.0

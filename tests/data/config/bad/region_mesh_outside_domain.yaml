version: 1
case: region_mesh_outside_domain
dimension: 2
fluid:
  regions:
    - mesh:
        file: ../../../../geometry/girder_rect_model.stl
        translate: [2.0, 0.0, 0.25]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }
domain:
  min: [-0.1, -0.1]
  max: [1.0, 0.6]
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

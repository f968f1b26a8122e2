version: 1
case: region_mesh_fill
dimension: 2
fluid:
  regions:
    - mesh:
        file: ../../../../geometry/girder_rect_model.stl
        slice_y: 0.0
        fill: true
walls:
  - tank: { min: [-1.0, -1.0], max: [1.0, 1.0] }
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

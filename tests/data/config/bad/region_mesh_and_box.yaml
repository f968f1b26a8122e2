version: 1
case: region_mesh_and_box
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.2]
      mesh: { file: ../../../../geometry/girder_rect_model.stl, slice_y: 0.0 }
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

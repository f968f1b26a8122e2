version: 1
case: region_mesh_open
dimension: 3
fluid:
  regions:
    - mesh: { file: ../../mesh/open_box.stl }
walls:
  - tank: { min: [-1.0, -1.0, -1.0], max: [2.0, 2.0, 2.0] }
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

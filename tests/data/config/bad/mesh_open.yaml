version: 1
case: mesh_open
dimension: 2
fluid:
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.2]
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 0.5] }
  - mesh:
      file: ../../mesh/open_box.stl
resolution:
  d0: 0.005
simulate:
  end_time: 1.0

# The real-size girder segment (geometry/girder_real_segment_mm.stl: deck slab on four PC
# I-girders, 12.2 m deep along the span, paper §5.2) voxelised at d0 = 3.3 cm, which gives
# about 10^6 wall particles: the voxelize benchmark in BENCHMARKS.md
# (`washout voxelize cases/girder_real_voxelize_3d.yaml`). A block of still water in front of
# the girder stands for the tsunami, which this case does not simulate.
version: 1
case: girder_real_voxelize_3d
dimension: 3
fluid:
  regions:
    - min: [-5.5, -6.1, 0.0]
      max: [-4.5, 6.1, 1.0]
walls:
  - mesh:
      file: ../geometry/girder_real_segment_mm.stl
      units: mm
      translate: [0.0, 0.0, 0.0]
resolution:
  d0: 0.033
  h_over_d0: 1.5
simulate:
  end_time: 1.0

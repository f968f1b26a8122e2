# Still water against a wall inclined at 30° to the horizontal (a staircase of wall particles
# on the lattice): the Neumann condition (eq. 16) on an oblique wall, whose markers do not
# fall on the fluid lattice. Same checks as hydrostatic_2d. Reference: exact hydrostatics.
version: 1
case: hydrostatic_slope_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [2.5, 1.0], carve: true }
walls:
  - tank: { min: [0.0, 0.0], max: [2.5, 1.3], open_top: true }
  - plane: { point: [1.0, 0.0], normal: [-0.5, 0.8660254037844386] }
domain:
  min: [-0.2, -0.2]
  max: [2.7, 1.5]
resolution:
  d0: 0.025
simulate:
  end_time: 20.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 1.0

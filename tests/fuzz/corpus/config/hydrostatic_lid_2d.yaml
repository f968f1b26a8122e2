# Still water around a fixed box submerged mid-depth: the box's underside is a lid (wall normal
# pointing down), where the Neumann condition must give the wall particle the lower pressure.
# Checks: hydrostatic pressure as in hydrostatic_2d, and the force on the box equal to the
# buoyancy rho g V (V = 0.3 m x 0.2 m per unit width). Reference: exact hydrostatics.
version: 1
case: hydrostatic_lid_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [1.0, 1.0], carve: true }
walls:
  - tank: { min: [0.0, 0.0], max: [1.0, 1.3], open_top: true }
  - box: { min: [0.35, 0.4], max: [0.65, 0.6] }
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.5]
resolution:
  d0: 0.025
simulate:
  end_time: 20.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 1.0

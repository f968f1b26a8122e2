# The floating box in 3D (issue 6): a 0.4 x 0.4 x 0.2 m box of density 500 kg/m3 released
# with its bottom 0.05 m in the water (half its floating draft) in a 1.2 m x 0.6 m tank of
# water 0.4 m deep. Archimedes: the draft is 0.1 m; with the water carved out by the box's
# initial overlap (0.008 m3) the centre and the level settle at 0.411 m. Coarse: d0 = 0.05,
# the box 4 particles tall (draft -4.5 % PMS, -1.5 % force-based); `--set resolution.d0=0.025`
# (8 tall, -2.4 % PMS, -1.2 % force-based) and `--set resolution.d0=0.016666666666666666` (12 tall, -1.3 %, 47 min on
# one thread); `--set 'walls[1].body.coupling=force'` for the force-based coupling
# (VALIDATION.md, "The floating box in 3D").
# Validates: the PMS and force-based couplings in 3D against Archimedes.
# Reference: Archimedes; the draft of a floating body of density rho_s is (rho_s/rho_w) H.
version: 1
case: floating_box_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0, 0.0], max: [1.2, 0.6, 0.4], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0, 0.0], max: [1.2, 0.6, 0.8], open_top: true }
  - name: box
    box: { min: [0.4, 0.1, 0.35], max: [0.8, 0.5, 0.55] }
    body:
      coupling: pms
      density: 500.0
domain:
  min: [-0.1, -0.1, -0.1]
  max: [1.3, 0.7, 0.9]
resolution:
  d0: 0.05
simulate:
  end_time: 3.0
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.5
  gauges:
    - { name: level_side, kind: level, at: [0.3, 0.3, 0.2] }

# Qiu et al. (2017), "Falling solid in water" (their Sec. 3.2; the experiment's curve in
# cases/qiu_falling_2d/reference/ with its source header): a 0.02 m x 0.02 m square of
# density 2120 kg/m3, released at rest with its centre at the free surface (its upper half in
# the air) of water 0.131 m deep in a tank 0.150 m wide (0.140 m high); it sinks and comes to rest
# on the floor. Set-up as coded by the repository the data comes from (PySPH,
# dineshadepu/rfc_old), put on the d0 = 0.002 lattice (faces on whole d0): the water 0.130 m
# deep and the square's centre at its surface, 1 mm lower than 0.131; the square 1 mm left of
# the tank's centre line. The floor is the body's `ground` support (a PMS body resting on walls
# alone sinks into them, ARCHITECTURE.md).
# Validates: the fluid-rigid coupling against experiment (issue 6): the centre's height against
# time, RMS error within 10 % of the 0.117 m travel of the experiment (tests/qiu.rs; VALIDATION.md).
# Reference: Qiu et al. 2017 (experimental curve, digitised by the data's source).
version: 1
case: qiu_falling_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [0.15, 0.130], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [0.15, 0.14], open_top: true }
  - name: solid
    box: { min: [0.064, 0.120], max: [0.084, 0.140] }
    body:
      coupling: pms
      density: 2120.0
      supports:
        - { name: floor, ground: { height: 0.0, mu: 0.5 } }
domain:
  min: [-0.01, -0.01]
  max: [0.16, 0.3]
resolution:
  d0: 0.002
simulate:
  end_time: 0.5
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.02

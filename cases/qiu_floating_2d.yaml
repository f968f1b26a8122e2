# Qiu et al. (2017), "Floating solid in water" (their Sec. 3.3; the experiment's curve in
# cases/qiu_floating_2d/reference/ with its source header): a 0.049 m x 0.024 m block of
# density 800.52 kg/m3 released at rest on the floor of a tank 0.150 m wide (0.140 m high),
# under water 0.052 m deep (the depth with the block in it); it rises, overshoots and settles
# floating (Archimedes: its centre at 0.0432 m). Set-up as coded by the repository the data
# comes from (PySPH, dineshadepu/rfc_old): the block centred across the tank, on the floor
# (the body's `ground` support), 0.050 m wide here so that its faces lie on the d0 = 0.002
# lattice (Archimedes' centre then 0.0432 m too).
# Validates: the fluid-rigid coupling against experiment (issue 6): the centre's height against
# time, RMS error within 10 % of the 0.039 m travel (tests/qiu.rs; VALIDATION.md).
# Reference: Qiu et al. 2017 (experimental curve, digitised by the data's source).
version: 1
case: qiu_floating_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [0.15, 0.052], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [0.15, 0.14], open_top: true }
  - name: solid
    box: { min: [0.050, 0.002], max: [0.100, 0.026] }
    body:
      coupling: pms
      density: 800.52
      supports:
        - { name: floor, ground: { height: 0.0, mu: 0.5 } }
domain:
  min: [-0.01, -0.01]
  max: [0.16, 0.3]
resolution:
  d0: 0.002
simulate:
  end_time: 1.5
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.02

# Qiu et al. (2017), "Floating solid in water" (their Sec. 3.3) in 3D: the experiment's curve
# in cases/qiu_floating_3d/reference/ with its source header. The set-up as coded in 3D by the
# repository the data comes from (PySPH, dineshadepu/rfc_old, wooden_block_rising_in_water_tank.py):
# a tank 0.150 m long, 0.140 m wide, water 0.052 m deep; a block 0.049 m x 0.048 m in plan,
# 0.024 m tall, of density 800.52 kg/m3, released at rest on the floor in the tank's middle.
# Here the tank is 0.152 m x 0.144 m and the block 0.048 m x 0.048 m, so that every face lies
# on the d0 = 0.004 and 0.002 lattices, centred, one lattice row above the floor (the body's
# `ground` support) as in the 2D case: water under it from the start. Unlike the 2D section
# (cases/qiu_floating_2d.yaml), water passes the block's ends, 0.048 m of it either side.
# Validates: the fluid-rigid coupling against experiment in 3D (issue 6): the centre's height
# against time, RMS error within 10 % of the 0.039 m travel (a documented run; VALIDATION.md).
# Coarse: d0 = 0.004 (the block 6 particles tall, 16 920 water + 31 448 wall particles, about
# 5 min on 2 threads: RMS 10.1 %); finer, one row (0.002 m) over the floor: `--set
# resolution.d0=0.002 --set 'walls[1].box.min=[0.052,0.048,0.002]' --set
# 'walls[1].box.max=[0.100,0.096,0.026]'` (8x the particles, 2.4 h on one thread: RMS 8.1 %; VALIDATION.md).
# Reference: Qiu et al. 2017 (experimental curve, digitised by the data's source).
version: 1
case: qiu_floating_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0, 0.0], max: [0.152, 0.144, 0.052], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0, 0.0], max: [0.152, 0.144, 0.08], open_top: true }
  - name: solid
    box: { min: [0.052, 0.048, 0.004], max: [0.100, 0.096, 0.028] }
    body:
      coupling: pms
      density: 800.52
      supports:
        - { name: floor, ground: { height: 0.0, mu: 0.5 } }
domain:
  min: [-0.02, -0.02, -0.02]
  max: [0.17, 0.16, 0.2]
resolution:
  d0: 0.004
simulate:
  end_time: 1.5
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.05
  gauges:
    - { name: level_side, kind: level, at: [0.125, 0.07, 0.03] }

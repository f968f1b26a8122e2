# The MARIN dam break of Buchner (2002) / Zhou et al. (1999) in 2D: a 1.2 m × 0.6 m column in
# a 3.22 m tank; the impact pressure on the opposite wall at sensor P1 (z = 0.151–0.160 m).
# Validates: the wall pressure during impact from the virtual-marker Neumann condition (the
# face pressure of the surface integral, gauge `p1_wall`) against the measured one, and the
# fluid's own pressure next to the sensor (`p1_fluid`).
# Reference: cases/dam_break_buchner_2d/reference/buchner_2002_dam_break_wall_pressure_P1_trixi.csv
# (digitised from Buchner 2002; T = t √(g/H), P = p/(ρ g H), H = 0.6 m).
version: 1
case: dam_break_buchner_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [1.2, 0.6] }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [3.22, 2.0], open_top: true }
domain:
  min: [-0.1, -0.1]
  max: [3.32, 4.0]
resolution:
  d0: 0.01
simulate:
  # T = 7.3, the end of the reference record.
  end_time: 1.8
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  turbulence: sps
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.05
  gauges:
    - { name: p1_wall, kind: wall_pressure, at: [3.22, 0.1555] }
    - { name: p1_fluid, kind: pressure, at: [3.215, 0.1555] }

# A sphere (radius 0.1 m, 2000 kg/m³) released from rest at the centre of a 1 m cube of water
# (issue 6: the force-based coupling's added mass in 3D; the 3D counterpart of
# cases/released_cylinder_2d.yaml). A documented run, not a test (64 000 particles at
# d0 = 0.025).
# Validates: the first step's acceleration against potential flow, (ρ_s − ρ_w) g /
# (ρ_s + ρ_w/2) = 3.924 m/s² with the added mass ½ ρ_w V of a sphere (Lamb 1932 §92):
# measured +9.8 / +2.8 / +1.7 % at d0 = 0.04 / 0.025 / 0.02 (5, 8 and 10 particles across;
# VALIDATION.md "A body released from rest").
# Reference: Lamb (1932) §92; the acceleration is v/Δt of bodies.csv's first row.
# Run: `cargo run --release -- simulate cases/released_sphere_3d.yaml` (12 s at d0 = 0.025 on
# 2 threads; `--set resolution.d0=0.02`: 63 s, 1.1 GB).
version: 1
case: released_sphere_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.3], open_top: true }
  - name: sphere
    mesh: { file: ../geometry/sphere_r100mm.stl, translate: [0.5, 0.5, 0.5] }
    body:
      coupling: force
      density: 2000.0
domain:
  min: [-0.1, -0.1, -0.1]
  max: [1.1, 1.1, 1.4]
resolution:
  d0: 0.025
simulate:
  end_time: 0.02
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.01

# The real girder segment of the wash-out cases (geometry/girder_real_segment_mm.stl, sliced
# at y = 0: an 8.6 m deck 0.22 m thick on four I-girders with 0.20 m webs and 0.25 m flanges,
# 1.60 m tall) submerged in still water on its two bearings (issue 6).
# Validates: the walls of a solid whose parts are thinner than the kernel support (at
# d0 = 0.2 its webs, flanges and deck are one particle thick; voxelize::ghost and the side
# rule, ARCHITECTURE.md "Thin parts"): the water's load is the buoyancy rho_w g A
# (A = 3.296 m2, 32.33 kN/m) and the bearings carry the rest of the weight (80.83 kN/m),
# (W - B)/2 = 24.25 kN/m each, with the girder at rest (tests/coupling.rs, at d0 = 0.2 and 0.1).
# Before the ghosts its load came out downward (-46 kN/m at the first step) and the water blew
# up within 0.3 s (fixed) or 0.9 s (on its bearings).
# Reference: Archimedes.
# Run: `cargo run --release -- simulate cases/girder_still_2d.yaml` (seconds).
version: 1
case: girder_still_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [74.0, 8.0], max: [86.0, 12.4], carve: true }
walls:
  - name: tank
    tank: { min: [74.0, 8.0], max: [86.0, 14.0], open_top: true }
  - name: girder
    mesh:
      file: ../geometry/girder_real_segment_mm.stl
      units: mm
      translate: [80.0, 0.0, 10.0]
    body:
      density: 2500.0
      supports:
        - { name: upstream, bearing: { at: [76.85, 10.0], mu: 0.6, seat_half_length: 0.75 } }
        - { name: downstream, bearing: { at: [83.15, 10.0], mu: 0.6, seat_half_length: 0.75 } }
domain:
  min: [73.0, 7.0]
  max: [87.0, 15.0]
resolution:
  d0: 0.2
simulate:
  end_time: 2.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.5

# The real girder segment of the wash-out cases (as cases/girder_still_2d.yaml) as a PMS body
# released in still water 0.2 m above two piers, one under each bearing line (issue 6: contact
# of the girder with piers, parry3d for the contact geometry). It sinks onto the piers' tops
# and rests there. The piers are boxes 1 m wide (x = 76.4-77.4 and 82.6-83.6 m, faces on the
# lattice) from the tank's floor to z = 9.8 m; the girder's underside is at z = 10 m at the start.
# Validates: a body's `contact` support (coupling::collide): the girder lands on the piers'
# tops by 1 s and rests on them, level and still (tests/coupling.rs, at d0 = 0.2; measured:
# lands at 0.34 s). That fall is too fast, close to the 0.26 s without drag: the PMS girder
# falls as if the water in its pockets and between the piers were not there, which holds the
# force-based girder back (`--set 'walls[3].body.coupling=force'`: 0.12 m in 3 s at d0 = 0.1;
# at d0 = 0.2 it stops on that water's compression at 0.86 s; VALIDATION.md "Contact with
# piers"). The case tests the contact, not the fall.
# Reference: the piers' geometry (the rest height); a fall without drag (0.26 s, the earliest).
# Run: `cargo run --release -- simulate cases/girder_pier_drop_2d.yaml` (seconds).
version: 1
case: girder_pier_drop_2d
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
  - name: pier_upstream
    box: { min: [76.4, 8.0], max: [77.4, 9.8] }
  - name: pier_downstream
    box: { min: [82.6, 8.0], max: [83.6, 9.8] }
  - name: girder
    mesh:
      file: ../geometry/girder_real_segment_mm.stl
      units: mm
      translate: [80.0, 0.0, 10.0]
    body:
      coupling: pms
      density: 2500.0
      supports:
        - { name: piers, contact: { with: [pier_upstream, pier_downstream], mu: 0.6 } }
domain:
  min: [73.0, 7.0]
  max: [87.0, 15.0]
resolution:
  d0: 0.2
simulate:
  end_time: 3.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.1

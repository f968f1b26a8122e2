# An anchored buoyant box (issue 6): a 0.4 × 0.2 m box of density 500 kg/m³ held fully
# submerged in a 2.4 m wide tank of still water 0.4 m deep by two anchors (which also keep it
# from turning: on a single anchor at its centre it was free to turn, and did, ARCHITECTURE.md).
# Validates: the chain of the force-based coupling (fluid loads → rigid body → supports) at
# rest: the anchors hold the net buoyancy (ρ_w − ρ_s) g V = 392.4 N/m within 1 % and the box
# stays where it is (tests/coupling.rs).
# Reference: Archimedes.
version: 1
case: anchored_box_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [2.4, 0.4], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [2.4, 0.8], open_top: true }
  - name: box
    box: { min: [1.0, 0.1], max: [1.4, 0.3] }
    body:
      density: 500.0
      supports:
        - { name: left, anchor: { at: [1.1, 0.2], capacity: 1.0e4 } }
        - { name: right, anchor: { at: [1.3, 0.2], capacity: 1.0e4 } }
domain:
  min: [-0.1, -0.1]
  max: [2.5, 0.9]
resolution:
  d0: 0.01
simulate:
  end_time: 1.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.1

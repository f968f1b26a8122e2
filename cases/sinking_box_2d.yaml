# A sinking box (issue 6): a 0.4 × 0.2 m box of density 2000 kg/m³, fully submerged in a
# 2.4 m wide tank of water 0.4 m deep, released with its bottom 0.05 m above the floor; it
# sinks and comes to rest on the floor (a `ground` support, Coulomb friction μ = 0.5).
# Validates: the force-based coupling with a support (DESIGN §2) and the deletion of the
# water squeezed out of the closing gap under it (isph::contact::SQUEEZE_GAP): it reaches the
# floor and rests there, level and still, and the water's vertical load at rest lies between
# no water under it (−p_top A) and the buoyancy ρ_w g V (tests/coupling.rs, at d0 = 0.02).
# The floor does not carry the submerged weight (ρ_s − ρ_w) g V alone: the lattice cannot
# keep the film that lets the water's pressure under a resting body.
# Reference: Archimedes (the two limits of the load at rest); free fall (the earliest arrival).
version: 1
case: sinking_box_2d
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
    box: { min: [1.0, 0.05], max: [1.4, 0.25] }
    body:
      density: 2000.0
      supports:
        - { name: floor, ground: { height: 0.0, mu: 0.5 } }
domain:
  min: [-0.1, -0.1]
  max: [2.5, 0.9]
resolution:
  d0: 0.01
simulate:
  end_time: 2.0
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.05
  gauges:
    - { name: level_left, kind: level, at: [0.1, 0.2] }

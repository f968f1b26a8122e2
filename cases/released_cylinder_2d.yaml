# A circular cylinder (radius 0.1 m, 2000 kg/m³) released from rest at the centre of a 2 m
# wide tank of water 2 m deep (issue 6: the force-based coupling's added mass).
# Validates: the moving wall's Neumann condition with the body's acceleration (eq. 16 with
# a_w, DESIGN §2), the coupling's sub-iterations and the load on the body, together: the
# water at rest has no drag, so the first step's acceleration is the potential-flow one,
# (ρ_s − ρ_w) V g / (ρ_s V + m_a) with the added mass m_a = ρ_w π r² of a circle (Lamb 1932,
# Hydrodynamics §92), g (ρ_s − ρ_w)/(ρ_s + ρ_w) = g/3 here (tests/added_mass.rs, at
# d0 = 0.02 and 0.01: 10 and 20 particles across). The tank's walls and surface lie 4.5
# diameters away: doubling the tank changed a released box's first acceleration by 0.7 %.
# Reference: Lamb (1932) §92 (the exact added mass of a circle); without it the body would
# start at (1 − ρ_w/ρ_s) g = g/2.
# Run: `cargo run --release -- simulate cases/released_cylinder_2d.yaml` (seconds).
version: 1
case: released_cylinder_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [2.0, 2.0], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [2.0, 2.5], open_top: true }
  - name: cylinder
    mesh: { file: ../geometry/cylinder_r100mm.stl, translate: [1.0, 0.0, 1.0] }
    body:
      coupling: force
      density: 2000.0
domain:
  min: [-0.1, -0.1]
  max: [2.1, 2.6]
resolution:
  d0: 0.02
simulate:
  end_time: 0.2
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.05

# Still water around a submerged fixed box (issue 5): the paper's rectangular model girder
# (geometry/girder_rect_model.stl) scaled ×4 to a 0.40 × 0.20 m section (40 × 20 d₀), rotated
# 20° about y and placed off the tank's centre line, so symmetry gives nothing for free.
# Validates: the force evaluation of DESIGN §2 — vertical force = buoyancy ρ g A within 1 %,
# horizontal force zero within 1 % of it, pair forces and surface integral within 2 % of
# each other (tests/forces.rs).
# Reference: Archimedes, ρ g A = 1000 · 9.81 · 0.08 = 784.8 N/m.
version: 1
case: buoyancy_box_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0], max: [1.2, 0.6], carve: true }
walls:
  - name: tank
    tank: { min: [0.0, 0.0], max: [1.2, 0.8], open_top: true }
  - name: box
    mesh:
      file: ../geometry/girder_rect_model.stl
      scale: 4.0
      rotate_deg: [0.0, 20.0, 0.0]
      translate: [0.45, 0.0, 0.18]
domain:
  min: [-0.1, -0.1]
  max: [1.3, 0.9]
resolution:
  d0: 0.01
simulate:
  end_time: 1.0
  beta: 0.8
  alpha: 0.1
output:
  frame_interval: 0.1

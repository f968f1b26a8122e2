# Periodic plane Poiseuille flow driven by a body force between two plates 1 m apart.
# Validates: the viscous term and the wall velocity of eq. 12 — beta = 0 (no-slip) gives the
# exact transient profile (Morris, Fox & Zhu 1997, eq. 21); beta = 1 (slip) a plug u = F t;
# in between a Navier slip length b = beta d/(1 - beta) (see VALIDATION.md).
# u_max = F L^2/(8 nu) = 1 m/s, Re = u_max L/nu = 10.
version: 1
case: poiseuille_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 0.1
  gravity: 0.0
  body_force: [0.8, 0.0]
  regions:
    - min: [0.0, 0.0]
      max: [0.3, 1.0]
walls:
  - plane: { point: [0.0, 0.0], normal: [0.0, 1.0] }
  - plane: { point: [0.0, 1.0], normal: [0.0, -1.0] }
domain:
  periodic: [x]
  min: [0.0, -0.2]
  max: [0.3, 1.2]
resolution:
  d0: 0.03333333333333333
  h_over_d0: 1.5
  kernel: wendland_c2
simulate:
  end_time: 5.0
  boundary: virtual_marker
  beta: 0.0
  alpha: 0.1
  # Without shifting the sheared rows cluster near the walls from t ~ 5 s and the run stops on
  # compression at 7.8 s; with it the channel reaches its steady profile (VALIDATION.md).
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.5
  gauges:
    - { name: u_centre, kind: velocity, at: [0.15, 0.5] }

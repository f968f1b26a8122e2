# A flat 2D channel fed by an inflow buffer and drained by an outflow plane (issue 6): the test
# of the open boundaries the tsunami scenarios need (paper §5.2: 10 m/s imposed continuously at a
# section). Scenario, completely:
# - Bed: a solid box, its top z = 0, from x = -0.3 m to 1.7 m. No wall upstream of the inflow:
#   the inflow buffer is the upstream boundary, the outflow plane the downstream one.
# - Inflow buffer: x in [0, 0.2] m (3.3 kernel supports at d0 = 0.02), water depth h_in = 0.2 m
#   on the bed, moving at U = 0.5 m/s along +x (Froude number U/sqrt(g h_in) = 0.36, subcritical
#   like the paper's 10 m/s at 15 m), making a new column of particles every d0 it travels; its
#   pressure is solved with the water downstream, except over its first kernel support
#   (0.06 m), where it is hydrostatic, rho g (0.2 - z), for the storage upstream
#   (ARCHITECTURE.md).
# - Initial water: x in [0, 1] m to 0.2 m at 0.5 m/s (the inflow's state, so the run starts
#   without an impulsive pressure shock).
# - Weir: a box from x = 1.0 to 1.1 m, 0.06 m high: the downstream control of the subcritical
#   flow, sized for q = U h_in = 0.1 m^2/s to hold the level near h_in (broad-crested weir,
#   E = h_in + U^2/(2g) = P + 1.5 (q^2/g)^(1/3) gives P = 0.062 m). Without it the free overfall
#   at the outflow draws the channel down to about 0.12 m, far from the level the buffer imposes.
# - Outflow plane: x = 1.1 m, the weir's downstream face: the water leaving the crest is deleted
#   there (a free overfall at the crest's end) before it falls as a nappe onto the bed beyond,
#   whose impact at d0 = 0.01 pushed a particle through the bed.
# - Shifting (as in the dam break): without it single particles sink through the bed after a
#   few seconds of channel flow (ARCHITECTURE.md).
# Validates: discharge through a downstream section = U h_in once steady; volume balance
# in (U h_in t) = out (deleted) + change of the stored water (particle volume m/rho0 = d0^2);
# kill-and-resume across checkpoints during inflow (tests/restart.rs).
# Reference: mass conservation (exact); tests/inflow.rs.
version: 1
case: inflow_channel_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [0.0, 0.0]
      max: [1.0, 0.2]
      velocity: [0.5, 0.0]
walls:
  - name: bed
    box: { min: [-0.3, -0.1], max: [1.7, 0.0] }
  - name: weir
    box: { min: [1.0, -0.1], max: [1.1, 0.06] }
domain:
  min: [-0.1, -0.2]
  max: [1.6, 0.6]
resolution:
  d0: 0.02
  h_over_d0: 1.5
  kernel: wendland_c2
inflow:
  min: [0.0, 0.0]
  max: [0.2, 0.4]
  depth: 0.2
  velocity: 0.5
outflow:
  x: 1.1
simulate:
  end_time: 6.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.1
  probe_interval: 0.01
  gauges:
    - { name: level_x040, kind: level, at: [0.4, 0.0] }
    - { name: level_x080, kind: level, at: [0.8, 0.0] }
    - { name: level_x095, kind: level, at: [0.95, 0.0] }
    - { name: u_x040, kind: velocity, at: [0.4, 0.1] }

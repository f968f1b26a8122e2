# The 3D counterpart of inflow_channel_2d (issue 6): a channel 0.2 m wide, periodic across (y),
# fed by the inflow buffer and ended by a weir whose downstream face is the outflow plane.
# Scenario: bed top z = 0 from x = -0.3 to 1.7 m; inflow buffer x in [0, 0.24] m over the whole
# width (2.3 kernel supports at d0 = 0.04; it must be at least 2), h_in = 0.2 m, U = 0.5 m/s
# along +x (q = 0.1 m^2/s per metre of width, 0.02 m^3/s);
# water x in [0, 1] m to 0.2 m at 0.5 m/s at the start; a weir 0.08 m high (two cells at
# d0 = 0.04; 0.062 m is the broad-crested height for q) from x = 1.0 to 1.1 m; outflow x = 1.1.
# Validates: the buffer's layers across a width (3D lattice), ids, the volume made = U h_in W t
# (tests/inflow.rs). Coarse here (d0 = 0.04, 5 rows over h_in, ~4 s on 2 cores to 2 s; before
# the 3D wall contact of 2026-12-17 a particle went through the bed at t = 1.67 s at CFL 0.25,
# which the case then avoided with cfl = 0.1). Finer: --set resolution.d0=0.02 (5000 fluid
# particles, ~2 min on 2 cores to t = 1.5 s).
version: 1
case: inflow_channel_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, 0.0, 0.0], max: [1.0, 0.2, 0.2], velocity: [0.5, 0.0, 0.0] }
walls:
  - name: bed
    box: { min: [-0.3, -0.1, -0.12], max: [1.7, 0.3, 0.0] }
  - name: weir
    box: { min: [1.0, -0.1, -0.12], max: [1.1, 0.3, 0.08] }
domain: { min: [-0.1, 0.0, -0.2], max: [1.6, 0.2, 0.6], periodic: [y] }
resolution: { d0: 0.04, h_over_d0: 1.3, kernel: wendland_c2 }
inflow: { min: [0.0, 0.0, 0.0], max: [0.24, 0.2, 0.4], depth: 0.2, velocity: 0.5 }
outflow: { x: 1.1 }
simulate:
  end_time: 2.0
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.1
  probe_interval: 0.01

# Girder wash-out under a gentle tsunami stream (issue 6; paper §5.2–5.3, Figs. 9–10), 2D
# section: surge_washout_2d with the inflow section 30 m from the storage's corner instead of
# 50 m (the paper's only difference between the two), so that 30 m of the released storage
# runs ahead of the imposed stream.
# Scenario, completely (the paper gives the storage level, its velocity and the inflow section;
# the rest is ours and stated here):
# - Axes: x streamwise, z up; the ground z = 0 is a solid bed from x = 27 m to 125 m.
# - Water storage (paper: initial level 15 m, initial velocity 10 m/s): water 15 m deep from
#   the inflow section (x = 30 m here) to its front at x = 60 m, all moving at 10 m/s along +x (so the run starts
#   from the inflow's own state, without an impulsive pressure shock).
# - Inflow section (paper: 10 m/s imposed continuously 30 m from the storage's left corner, the
#   corner at x = 0): an inflow buffer x in [28, 30] m, 15 m deep at 10 m/s, which makes a new
#   layer every d0 it travels and is the upstream boundary (nothing is modelled upstream of it;
#   its first kernel support is hydrostatic, ARCHITECTURE.md "Inflow"). Froude number
#   U/sqrt(g h) = 0.82.
# - Girder: the real-size segment of geometry/ (8.6 m deck on four I-girders, 1.60 m tall,
#   sliced at y = 0), its bottom flanges at z = 10 m (the paper: water levels over 10 m), centred
#   at x = 80 m, 20 m downstream of the storage's front. Concrete 2500 kg/m3 (8240 kg per metre
#   of span). It rests on two bearings under its outer girders (x = 76.85 and 83.15 m, z = 10 m),
#   Coulomb friction mu = 0.6, each on a seat 1.5 m long (the pier cap: the girder falls once a
#   bearing slides 0.75 m off its seat), no anchor and no stopper. A 2D section has no piers
#   (they would dam the flow): the seats are all there is of them. Off its seats it falls onto
#   the bed, a `contact` support (mu = 0.6, coupling::collide).
# - Outflow: water is deleted at x = 120 m.
# - Resolution: d0 = 0.2 m (the 1.6 m girder 8 d0 tall, its 0.2 m webs one d0: coarse; the
#   paper used 0.06 m in 3D).
# Runs: `cargo run --release -- simulate cases/gentle_washout_2d.yaml`; results in VALIDATION.md.
version: 1
case: gentle_washout_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - min: [28.0, 0.0]
      max: [60.0, 15.0]
      velocity: [10.0, 0.0]
walls:
  - name: bed
    box: { min: [27.0, -1.0], max: [125.0, 0.0] }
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
        - { name: bed, contact: { with: [bed], mu: 0.6 } }
domain:
  min: [26.0, -2.0]
  max: [126.0, 40.0]
resolution:
  d0: 0.2
inflow:
  min: [28.0, 0.0]
  max: [30.0, 30.0]
  depth: 15.0
  velocity: 10.0
outflow:
  x: 120.0
simulate:
  end_time: 10.0
  beta: 0.8
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.25
  probe_interval: 0.01
  gauges:
    - { name: level_x70, kind: level, at: [70.0, 0.0] }
    - { name: u_x70, kind: velocity, at: [70.0, 5.0] }
post:
  # The paper's 15 Hz flume-scale low-pass (§4.2) at this scale by Froude similarity, with the
  # girder width 8.6 m against the model's 0.10 m: 15 Hz · sqrt(0.10/8.6) = 1.6 Hz.
  cutoff_hz: 1.6
  order: 4
  body: girder
  design: { width: 8.6, depth: 1.6, velocity_gauge: u_x70 }

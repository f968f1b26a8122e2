# A plane jet striking a plate normally, without gravity: the force evaluations against the
# momentum theorem (issue 5). A jet of depth h = 0.1 m at U = 2 m/s, fed by an inflow buffer,
# meets the plate's face at x = 1.0 m and turns into two sheets along it, which leave with no
# x-momentum: the steady load on the plate is rho U^2 h = 400 N/m, all of it pressure
# (the stagnation pressure rho U^2/2 = 2 kPa at the jet's axis). The plate is long enough that
# the sheets stay on it to t = 1.5 s, and the domain holds the first impact's splash.
# Validates: the pair forces and the surface integral on a stagnation flow with an exact
# steady load, and the fluid's own momentum balance (tests/jet_on_plate.rs at d0 = 0.01, 10
# particles across the jet; d0 = 0.02 and 0.005 as documented runs, VALIDATION.md).
# Reference: the momentum theorem for a jet turned through 90 degrees both ways (e.g. White,
# Fluid Mechanics, sec. 3.4).
version: 1
case: jet_on_plate_2d
dimension: 2
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 0.0
  regions:
    - min: [0.0, 0.45]
      max: [0.5, 0.55]
      velocity: [2.0, 0.0]
walls:
  - name: plate
    box: { min: [1.0, -3.0], max: [1.1, 4.0] }
domain:
  min: [-3.5, -5.0]
  max: [1.3, 6.0]
resolution:
  d0: 0.01
  h_over_d0: 1.5
  kernel: wendland_c2
inflow:
  min: [0.0, 0.45]
  max: [0.2, 0.55]
  depth: 0.1
  velocity: 2.0
simulate:
  end_time: 1.5
  boundary: virtual_marker
  # Free slip: the sheets lose no momentum to the plate, so the load is the jet's.
  beta: 1.0
  alpha: 0.1
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
output:
  frame_interval: 0.05
  gauges:
    - { name: u_jet, kind: velocity, at: [0.7, 0.5] }

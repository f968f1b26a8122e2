# Yeh & Petroff's dam-break bore on a tall square column (issue 5's measured bore force), 3D.
# Set-up as published (Raad & Bidoae 2005, Figs. 17-18; PySPH db_3d_yeh.py), reference data in
# cases/yeh_petroff_3d/reference/ with their source headers:
# - tank 1.6 m long x 0.61 m wide, here 0.60 m (y from -0.30 to 0.30) so that the side walls
#   lie on the particle lattice at d0 = 0.02 and 0.01 (at 0.61 m, 30.5 d0, a row of water sat on
#   one side wall and leaked through it; `check` warns about such faces); open top, its walls
#   0.45 m high here (the bore runs up the column, not the walls; lower walls save particles);
# - water column 0.4 m long x the tank's width x 0.3 m high behind the gate (x < 0.4), released at
#   t = 0 (no gate is modelled: it lifts fast in the experiment);
# - the bed downstream of the gate is dry here. The PySPH set-up puts a 0.01 m layer of water
#   on it; at d0 = 0.02 that is a single lattice layer, which the bore pushed through the floor
#   (a blow-up at 0.47 s, before the 3D wall contact of 2026-12-17; on 2026-12-25 a 0.02 m
#   layer ran to 1 s with no particle below the floor, VALIDATION.md). At d0 = 0.01
#   the wet bed runs (cases/yeh_petroff_wet_3d.yaml, the documented validation run): the
#   filtered peak force is then -2.2 % of the measured where the dry bed gives -30 %.
# - the square column 0.12 x 0.12 m, centre at x = 0.96 m on the centre line, through the
#   whole height (to 0.56 m here);
# - the velocity probe at (0.814, 0, 0.026) m, 0.086 m upstream of the column's face.
# Time: the velocity record's t = 0 is the bore's arrival at the velocity probe (its first point,
# at 0.009 s, is already 2.1 m/s), so the run's time is shifted by that arrival, the first probe
# time with water over the probe (gauge `probe_level` above the probe's 0.026 m). The force
# record cannot share that origin: it stays near zero until 0.38 s, while the column's face is
# 0.086 m behind the probe (VALIDATION.md). Test: tests/yeh_petroff.rs at d0 = 0.03.
# Forces: forces.csv, wall `column` (Fx is the streamwise force the data gives).
# End: 0.6 s, past the force peak and the velocity record's first 0.35 s after the bore's
#   arrival at the probe (0.22-0.24 s). Run on (--set simulate.end_time=1.0) it stops at 0.73 s
#   at d0 = 0.02, when the far wall's run-up throws spray over the domain's top (0.9 m; raise
#   domain.max to go further); before the 3D wall contact of 2026-12-17 a particle fell
#   through the floor at the far wall at 0.59 s.
# Coarse by default (d0 = 0.02 m: 6 particles across the column) so that it runs in minutes
# here; the issue's validation resolution is about 1 cm (--set resolution.d0=0.01, hours).
version: 1
case: yeh_petroff_3d
dimension: 3
fluid:
  density: 1000.0
  viscosity: 1.0e-6
  gravity: 9.81
  regions:
    - { min: [0.0, -0.30, 0.0], max: [0.4, 0.30, 0.3] }
walls:
  - name: tank
    tank: { min: [0.0, -0.30, 0.0], max: [1.6, 0.30, 0.45], open_top: true }
  - name: column
    box: { min: [0.90, -0.06, -0.1], max: [1.02, 0.06, 0.56] }
domain:
  min: [-0.1, -0.4, -0.1]
  max: [1.7, 0.4, 0.9]
resolution:
  d0: 0.02
  h_over_d0: 1.3
simulate:
  end_time: 0.6
  boundary: virtual_marker
  beta: 0.8
  alpha: 0.1
  turbulence: sps
  shifting: { coefficient: 2.0, max_fraction: 0.1 }
post:
  cutoff_hz: 15
  order: 4
  body: column
output:
  frame_interval: 0.05
  gauges:
    - { name: probe, kind: velocity, at: [0.814, 0.0, 0.026] }
    - { name: probe_level, kind: level, at: [0.814, 0.0, 0.0] }

# The main job: `cargo run --release -- run` runs every out-of-date stage of this pipeline:
# girder wash-out under a tsunami surge (issue 6, paper §5.2), the real-size girder section on
# its bearings at d0 = 0.2 m: simulate (about 2 min on 2 cores), post (filtered forces, peaks,
# design formulas, the motion verdict) and the report (report/report.html).
version: 1
case: cases/surge_washout_2d.yaml
stages: [simulate, post, report]

# The main job: `cargo run --release -- run` runs every out-of-date stage of this pipeline.
# Until the wash-out case lands (issue 6) it runs the 2D dam break of the ISPH core, then the
# post stage (filtered wall forces, peaks, gauges) and the report (report/report.html).
version: 1
case: cases/dam_break_2d.yaml
stages: [simulate, post, report]

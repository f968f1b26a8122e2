# The main job: `cargo run --release -- run` runs every out-of-date stage of this pipeline.
# Until the wash-out case lands (issue 6) it runs the 2D dam break of the ISPH core.
version: 1
case: cases/dam_break_2d.yaml
stages: [simulate]

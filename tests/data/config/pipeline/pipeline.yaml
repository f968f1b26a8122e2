version: 1
case: cases/dam_break_2d.yaml

version: 1
case: cases/nowhere.yaml
stages: [simulate]

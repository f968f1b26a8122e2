version: 1
case: x
dimension: 2
fluid:
  regions:
    - min: ["2 cm", 0]
      max: [1, 1]
resolution: {d0: 0.1}
simulate: {end_time: 1}

version: 1
case: x
dimension: 2
fluid:
  regions: []
resolution: {d0: 0.1}
simulate: {end_time: 1}
domain: {periodic: [x

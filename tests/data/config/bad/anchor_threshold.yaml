version: 1
case: x
dimension: 2
fluid:
  regions:
    - &r { min: [0, 0], max: [1, 1] }
    - *r
resolution: {d0: 0.1}
simulate: {end_time: 1, free_surface: {threshold: 0}}

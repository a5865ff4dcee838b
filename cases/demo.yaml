# hywave demo: a coarse regular-wave flume (FNPF), second-order Stokes waves
# H = 0.1 m, T = 2 s in 0.66 m of water, generated at the left, absorbed at the right.
# `make demo` runs it and plots the gauges against theory (out/demo/gauges.png).
name: demo
water_depth: 0.66
tank: {x_min: 0.0, x_max: 30.0}
time: {end: 24.0, dt: 0.02}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 30.0, nx: 601, nz: 8}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 25.0, x_max: 30.0, kind: absorb}
gauges:
  - {name: g6, x: 6.0}
  - {name: g12, x: 12.0}
  - {name: g18, x: 18.0}
  - {name: g24, x: 24.0}
output: {gauges_every: 0.02, fields_every: 1.0}

# FNPF-only flume, one mistake: a current given to a Stokes wave (only the stream-function wave takes one).
name: flume_fnpf
gravity: 9.81
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto}
waves:
  type: stokes2
  height: 0.1
  current: 0.05
  period: 2.0
  ramp_time: 4.0
fnpf:
  domains:
    - {x_min: 0.0, x_max: 40.0, nx: 2400, nz: 10, sides: walls}
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 32.0, x_max: 40.0, kind: absorb}
  solver: {tolerance: 1.0e-8, max_iterations: 50}
gauges:
  - {name: g10, x: 10.0}
  - {name: g25, x: 25.0}
output: {gauges_every: 0.01}

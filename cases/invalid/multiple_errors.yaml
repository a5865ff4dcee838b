# FNPF-only regular-wave flume with five mistakes, all reported at once:
# 'gravty' (line 4), cfl 1.5 (line 7), nz: 2 (line 15), kind 'absorbe' (line 19),
# gauge name g10 given twice (line 23).
gravty: 9.81
name: flume_fnpf
water_depth: 0.66
time: {end: 30.0, dt: auto, cfl: 1.5}
tank: {x_min: 0.0, x_max: 40.0}
waves:
  type: stokes2
  height: 0.1
  period: 2.0
fnpf:
  domains:
    - {x_min: 0.0, x_max: 40.0, nx: 2400, nz: 2, sides: walls}
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 32.0, x_max: 40.0, kind: absorbe}
  solver: {tolerance: 1.0e-8, max_iterations: 50}
gauges:
  - {name: g10, x: 10.0}
  - {name: g10, x: 25.0}
output: {gauges_every: 0.01}

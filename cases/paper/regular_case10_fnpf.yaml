# The paper's regular case 10 (Zhu et al. 2023, Table 1): FNPF only, 2400 x 10 points.
# 40 m flume, still-water depth 0.66 m, second-order Stokes waves H = 0.1 m, T = 2.0 s,
# generated in a 4 m relaxation zone at the left, absorbed over the last 5 m.
# Compare the gauge at x = 25 m with theory: tools/wavemetrics.py OUT --gauge g25 --period 2
# The coupled case 6 generates the same wave: its gauges against this run's, with
#   tools/wavemetrics.py OUT6 --gauge g25 --period 2 --reference OUT10
name: regular_case10_fnpf
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: 0.01}
waves: {type: stokes2, height: 0.1, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 40.0, nx: 2400, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 35.0, x_max: 40.0, kind: absorb}
  solver: {tolerance: 1.0e-8, max_iterations: 50}
gauges:
  - {name: g8, x: 8.0}
  - {name: g15, x: 15.0}
  - {name: g17, x: 17.0}   # g17, g20: the fully nonlinear reference of the coupled case 6
  - {name: g20, x: 20.0}
  - {name: g25, x: 25.0}
  - {name: g30, x: 30.0}
output: {gauges_every: 0.01, fields_every: 1.0}

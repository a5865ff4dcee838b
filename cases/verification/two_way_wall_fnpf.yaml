# The FNPF-only reference of two_way_wall_coupled.yaml: the same waves and the same wall
# at 11 m, the FNPF over the whole tank.
name: two_way_wall_fnpf
water_depth: 0.66
tank: {x_min: 0.0, x_max: 11.0}
time: {end: 30.0, dt: 0.01}
waves: {type: linear, height: 0.05, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 11.0, nx: 506, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
gauges: [{name: g5, x: 5.0}, {name: g5.5, x: 5.5}, {name: g6, x: 6.0}, {name: g6.5, x: 6.5},
         {name: g9, x: 9.0}, {name: g10.5, x: 10.5}]
output: {gauges_every: 0.01, fields_every: 2.0}

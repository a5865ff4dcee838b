# The coarse coupled flume (cases/demo.yaml), one mistake: two coupling regions at the same end of the SPH domain.
name: two_regions_one_end
water_depth: 0.66
tank: {x_min: 0.0, x_max: 19.9}
time: {end: 20.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 19.0, nx: 381, nz: 8}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 13.0, x_max: 19.0, kind: absorb}
  time_step: 0.02
sph:
  x_min: 10.0
  x_max: 19.9
  dx: 0.033
  kernel: wendland_c2
  damping_zones: [{x_min: 16.0, x_max: 19.9}]
coupling:
  source: fnpf
  regions: [{x_min: 10.0, x_max: 13.0}, {x_min: 10.0, x_max: 11.0}]
gauges:
  - {name: g6, x: 6.0}
  - {name: g9, x: 9.0}
  - {name: g12, x: 12.0}
  - {name: g14, x: 14.0}
output: {gauges_every: 0.02, fields_every: 1.0}

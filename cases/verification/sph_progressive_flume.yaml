# A progressive-wave SPH flume for the SPH's dissipation (docs/validation/sph_dissipation.md):
# the paper's case 11 (H = 0.1 m, T = 2 s, d = 0.66 m, second-order piston) shortened to
# 12 m with a sponge over 8-12 m, dx = 0.02 (5 particles per wave height), 20 s. Thirteen
# gauges every 0.5 m over 1.5-7.5 m; over 10-20 s (five periods) their first harmonics,
# split into an incident and a reflected wave that decay alike, give the incident wave's
# decay per metre (tools/sph_wave_decay.py, which also gives the plain fit of ln H). A real
# 2D flume's laminar boundary layers lose about 0.05 % per metre here.
name: sph_progressive_flume
water_depth: 0.66
tank: {x_min: 0.0, x_max: 12.0}
time: {end: 20.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
sph:
  x_min: 0.0
  x_max: 12.0
  dx: 0.02
  kernel: gaussian
  damping_zones: [{x_min: 8.0, x_max: 12.0}]
  wave_maker: {type: piston, x: 0.0, order: 2}
gauges:
  - {name: g1_5, x: 1.5}
  - {name: g2, x: 2}
  - {name: g2_5, x: 2.5}
  - {name: g3, x: 3}
  - {name: g3_5, x: 3.5}
  - {name: g4, x: 4}
  - {name: g4_5, x: 4.5}
  - {name: g5, x: 5}
  - {name: g5_5, x: 5.5}
  - {name: g6, x: 6}
  - {name: g6_5, x: 6.5}
  - {name: g7, x: 7}
  - {name: g7_5, x: 7.5}
output: {gauges_every: 0.01, fields_every: 0}

# A progressive-wave SPH flume for the SPH's dissipation (docs/validation/sph_dissipation.md):
# the paper's case 11 (H = 0.1 m, T = 2 s, d = 0.66 m, second-order piston) shortened to
# 12 m with a sponge over 8-12 m, dx = 0.02 (5 particles per wave height), 14 s. The mean
# height at the five gauges 2-6 m over 10-14 s gives the height's decay per metre
# (tools/sph_wave_decay.py); a real 2D flume's laminar boundary layer loses about 0.05 %
# per metre here (Hunt 1952).
name: sph_progressive_flume
water_depth: 0.66
tank: {x_min: 0.0, x_max: 12.0}
time: {end: 14.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
sph:
  x_min: 0.0
  x_max: 12.0
  dx: 0.02
  kernel: gaussian
  damping_zones: [{x_min: 8.0, x_max: 12.0}]
  wave_maker: {type: piston, x: 0.0, order: 2}
gauges:
  - {name: g2, x: 2.0}
  - {name: g3, x: 3.0}
  - {name: g4, x: 4.0}
  - {name: g5, x: 5.0}
  - {name: g6, x: 6.0}
output: {gauges_every: 0.01, fields_every: 0}

# The paper's regular case 11 (Zhu et al. 2023, Table 1): SPH only. 40 m flume, still-water
# depth 0.66 m, a second-order piston wave maker (Madsen 1971) at x = 0 for Stokes-2 waves
# H = 0.1 m, T = 2.0 s, a damping zone over the last 5 m, gauges at x = 25 m and one
# wavelength from the paddle. dx = 0.01 as in the paper (about 264 000 particles).
name: regular_case11_sph
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
sph:
  x_min: 0.0
  x_max: 40.0
  dx: 0.01
  kernel: gaussian
  damping_zones: [{x_min: 35.0, x_max: 40.0}]
  wave_maker: {type: piston, x: 0.0, order: 2}
gauges: [{name: g_1L, x: 4.52}, {name: g25, x: 25.0}]
output: {gauges_every: 0.01, fields_every: 1.0}

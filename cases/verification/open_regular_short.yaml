# How far the SPH carries a regular wave past an open boundary, kernel against kernel
# (docs/validation.md, "Which kernel"): the paper's case-6 wave (Stokes-2, H = 0.1 m,
# T = 2 s, d = 0.66 m) fed by theory into the SPH (15-31 m, dx = 0.02 m, H/dx = 5) through
# the relaxation zone 15.0-19.6 m (the paper's coupling region), with a 4 m sponge, 14 s.
# Heights along the flume and MAE at 25 m over the window 10-14 s:
#   tools/wavemetrics.py OUT --envelope --window 10 14 --positions 17,20,22.5,25
#   tools/wavemetrics.py OUT --gauge g25 --period 2 --window 10 14
# Run it with --set sph.kernel=wendland_c2 for the other kernel.
name: open_regular_short
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 14.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
sph:
  x_min: 15.0
  x_max: 31.0
  dx: 0.02
  kernel: gaussian
  damping_zones: [{x_min: 27.0, x_max: 31.0}]
coupling:
  source: theory
  regions: [{x_min: 15.0, x_max: 19.6}]
gauges: [{name: g17, x: 17.0}, {name: g20, x: 20.0}, {name: g22, x: 22.5}, {name: g25, x: 25.0}]
output: {gauges_every: 0.01, fields_every: 1.0}

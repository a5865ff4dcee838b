# Regular waves through an open relaxation boundary (the paper's §4.2 with an
# analytic far field): SPH from 15 to 40 m fed by second-order Stokes waves H = 0.1 m,
# T = 2 s in d = 0.66 m through the relaxation zone 15.0-19.6 m (the paper's coupling
# region), a 5 m sponge and a wall at the right, gauge at 25 m.
name: regular_sph_open
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
sph:
  x_min: 15.0
  x_max: 40.0
  dx: 0.02
  kernel: gaussian   # the paper's; Wendland C2 at h = 1.33 dx loses 4 %/m of H (docs/validation.md)
  damping_zones: [{x_min: 35.0, x_max: 40.0}]
coupling:
  source: theory
  regions: [{x_min: 15.0, x_max: 19.6}]
gauges: [{name: g17, x: 17.0}, {name: g20, x: 20.0}, {name: g25, x: 25.0}]
output: {gauges_every: 0.01, fields_every: 2.0}

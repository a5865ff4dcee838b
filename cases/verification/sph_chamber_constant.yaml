# SPH pneumatic chamber at a constant pressure: a closed tank 1.5 m long with 0.5 m of
# water, a lip wall 0.03 m thick (3 dx) hanging 0.25 m into the water at x = 0.98-1.01 m,
# and a chamber over the water behind it (x = 1.01-1.5 m) whose air is held at 200 Pa,
# ramped in over 2 s (sph/chamber.hpp). Once settled the mean level inside stands
# P / (rho g) = 20.4 mm below the level outside; target within 3 %. Scored by
# tools/sph_chamber.py.
name: sph_chamber_constant
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.5}
time: {end: 15.0}
sph: {x_min: 0.0, x_max: 1.5, dx: 0.01, kernel: gaussian}
structures:
  - {name: lip, polygon: [[0.98, -0.25], [1.01, -0.25], [1.01, 0.2], [0.98, 0.2]]}
chambers:
  - {name: owc, x_min: 1.01, x_max: 1.5, ceiling: 0.2, pto: {type: constant, pressure: 200, ramp_time: 2.0}}
gauges: [{name: outside, x: 0.5}, {name: inside, x: 1.25}]
output: {gauges_every: 0.02, fields_every: 1.0}

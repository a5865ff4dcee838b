# SPH thin wall: a fixed wall three particles thick (0.03 m at dx = 0.01) through the
# surface of still water, 0.3 m into the 0.5 m depth, in the middle of a closed tank 1 m
# long, 10 s from rest. Each side sees only its own ghosts (sph/structure.hpp, regional
# ghosts): the water must stay at rest with the same level on both sides, push the wall
# equally from both sides (fx ~ 0 against rho g a^2 / 2 = 441 N/m per side), carry the
# buoyancy of its submerged part, and no particle may cross it. Scored by
# tools/sph_structure.py.
name: sph_thin_wall
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 10.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.01, kernel: gaussian}
structures:
  - {name: wall, polygon: [[0.48, -0.3], [0.51, -0.3], [0.51, 0.1], [0.48, 0.1]]}
gauges: [{name: g_left, x: 0.3}, {name: g_right, x: 0.7}]
output: {gauges_every: 0.05, fields_every: 1.0}

# SPH wall standing on the bed: a wall 0.06 m thick (6 dx at dx = 0.01) rising from the
# bed of 0.5 m of still water to 0.2 m under the surface, in the middle of a closed tank
# 1 m long, 10 s from rest (an OWC's submerged front wall, cases/paper/owc_coupled.yaml).
# The bed's ghosts beneath it take their values in the water beside it, a point reflection
# through its feet's corners (sph/structure.hpp, Structures::mirror_out). The water
# presses on its top only, fz = -p(-0.2 m) x 0.06 m, and must stay at rest:
#   tools/sph_structure.py OUT --standing --polygon "0.47,-0.5 0.53,-0.5 0.53,-0.2 0.47,-0.2"
name: sph_standing_wall
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 10.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.01, kernel: gaussian}
structures:
  - {name: wall, polygon: [[0.47, -0.5], [0.53, -0.5], [0.53, -0.2], [0.47, -0.2]]}
gauges: [{name: g_left, x: 0.3}, {name: g_right, x: 0.7}]
output: {gauges_every: 0.05, fields_every: 1.0}

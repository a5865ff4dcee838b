# SPH hydrostatic structure: a fully submerged rectangle 0.2 m x 0.1 m held fixed in the
# middle of a closed tank 1 m long, 0.5 m deep, dx = 0.01, 10 s from rest. Its regional
# ghost particles (sph/structure.hpp) must carry the buoyancy: fz equal to g times the
# mass of the water it displaces within 1 %, fx and the moment about its centroid ~ 0, and
# no particle may enter it. Scored by tools/sph_structure.py.
name: sph_submerged_body
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 10.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.01, kernel: gaussian}
structures:
  - {name: block, polygon: [[0.4, -0.3], [0.6, -0.3], [0.6, -0.2], [0.4, -0.2]]}
gauges: [{name: g_mid, x: 0.2}]
output: {gauges_every: 0.05, fields_every: 1.0}

# SPH hydrostatic tank: 1 m x 0.5 m of still water between two walls, fixed ghost
# particles for the bed and the walls, dx = 0.01, 10 s. The pressure along the bed must
# stay within 1 % of rho0 g d, the largest speed below 1 % of sqrt(g d), no particle may
# enter a wall, and the mass is exact (closed tank, no insertion or deletion).
name: sph_hydrostatic
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 10.0, dt: auto, cfl: 0.25}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.01, kernel: gaussian}
gauges: [{name: g_mid, x: 0.5}]
probes:
  - {name: bed_left, x: 0.1, z: -0.49}
  - {name: bed_mid, x: 0.5, z: -0.49}
  - {name: bed_right, x: 0.9, z: -0.49}
output: {gauges_every: 0.05, fields_every: 1.0}

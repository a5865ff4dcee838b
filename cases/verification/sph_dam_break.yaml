# SPH dam break: a water column H = 1 m high and 2H wide at the left of a tank 5.366H
# long (Colagrossi & Landrini 2003; the SPHinXsys benchmark), to t = 20 sqrt(H/g) = 6.39 s.
# The bed is at z = -1 (water_depth: 1), the column's top at z = 0.
# Watch: the front position x_f(t), the pressure on the far wall (probe p_wall), the
# total energy.
name: sph_dam_break
water_depth: 1.0
tank: {x_min: 0.0, x_max: 5.366}
time: {end: 6.39, dt: auto, cfl: 0.25}
initial: {type: water_column, x_max: 2.0}
sph: {x_min: 0.0, x_max: 5.366, dx: 0.025, kernel: wendland_c2, c0: 31.3}
gauges: [{name: g_wall, x: 5.3}]
probes: [{name: p_wall, x: 5.35, z: -0.81}]
output: {gauges_every: 0.01, fields_every: 0.2}

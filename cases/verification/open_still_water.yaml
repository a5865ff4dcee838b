# Still water through two open relaxation boundaries: the SPH domain [1, 5] m,
# 0.5 m deep, open at both ends to a still far field (coupling.source: still), relaxation
# zones 1-2 m and 4-5 m, open zones one kernel support outside them. Nothing may move:
# mass ledger error <= 0.1 %, largest speed <= 1 % of sqrt(g d), surface flat within dx/4,
# particle count steady.
name: open_still_water
water_depth: 0.5
tank: {x_min: 0.0, x_max: 6.0}
time: {end: 20.0, dt: auto, cfl: 0.25}
sph: {x_min: 1.0, x_max: 5.0, dx: 0.025, kernel: gaussian}
coupling:
  source: still
  regions: [{x_min: 1.0, x_max: 2.0}, {x_min: 4.0, x_max: 5.0}]
gauges: [{name: g_open_l, x: 1.2}, {name: g_mid, x: 3.0}, {name: g_open_r, x: 4.8}]
probes: [{name: p_bed, x: 3.0, z: -0.49}]
output: {gauges_every: 0.05, fields_every: 5.0}

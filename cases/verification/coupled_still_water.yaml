# Coupled still water (docs/design.md §6 verification): the FNPF over 0-7.5 m, the SPH over
# 5-12.5 m, coupled two ways through the region 5.0-7.5 m (the SPH's open relaxation zone and
# the FNPF's coupling zone). Nothing may move: FNPF |eta| <= 1e-4 m, SPH speeds <= 1 % of
# sqrt(g d), and the mass ledger within 0.1 %. The SPH first settles its start lattice for
# 8 s (damping time L / (pi sqrt(g d)) = 0.94 s); the 20 s run starts after it.
name: coupled_still_water
water_depth: 0.66
tank: {x_min: 0.0, x_max: 12.5}
time: {end: 20.0, dt: auto, cfl: 0.25}
fnpf:
  domains: [{x_min: 0.0, x_max: 7.5, nx: 301, nz: 8, sides: walls}]
  order: 6
  time_step: same
sph:
  x_min: 5.0
  x_max: 12.5
  dx: 0.03
  kernel: gaussian
  surface_reading: volume   # the FNPF receives the SPH's volume (fraction: 5.5e-4 m in the FNPF)
  settle_time: 8.0          # the lattice settles before t = 0 (without: 3.1e-4 m in the FNPF)
coupling:
  source: fnpf
  regions: [{x_min: 5.0, x_max: 7.5}]
gauges: [{name: g2, x: 2.0}, {name: g6, x: 6.0}, {name: g10, x: 10.0}]
probes: [{name: p9, x: 9.0, z: -0.3}]
output: {gauges_every: 0.05, fields_every: 5.0}

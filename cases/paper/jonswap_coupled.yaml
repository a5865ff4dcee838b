# The paper's irregular case (Zhu et al. 2023, §5.1.3, Fig. 5): JONSWAP sea, Hs = 0.15 m,
# Tp = 2.0 s, gamma 3.3, depth 0.66 m, in the coupled flume: FNPF 0-11 m (900 x 10, a 4 m
# generation zone), SPH from L_a = 6.0 m to the wall at 24.99 m (a whole number of dx) with a 5 m sponge, coupling
# region 6.0-11.0 m (about one peak wavelength, as in the regular cases). The paper runs
# dx = 0.01; this file has 0.03 (22 layers, 5 per Hs), --set sph.dx=0.01 for the paper's.
# The gauge at 15 m against the linear-theory record of the same sea (theory.csv):
#   /usr/bin/python3 tools/irregular_compare.py OUT --gauge g15 --window 10 30
name: jonswap_coupled
water_depth: 0.66
tank: {x_min: 0.0, x_max: 24.99}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: jonswap, hs: 0.15, tp: 2.0, gamma: 3.3, seed: 1, components: 256, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 11.0, nx: 900, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
  solver: {tolerance: 1.0e-8, max_iterations: 50}
  time_step: 0.01
sph:
  x_min: 6.0
  x_max: 24.99
  dx: 0.03
  kernel: gaussian   # the paper's; Wendland C2 at h = 1.33 dx loses 4 %/m of H (docs/validation.md)
  damping_zones: [{x_min: 20.0, x_max: 24.99}]
coupling:
  source: fnpf
  regions: [{x_min: 6.0, x_max: 11.0}]
gauges: [{name: g5, x: 5.0}, {name: g8, x: 8.0}, {name: g11, x: 11.0}, {name: g15, x: 15.0},
         {name: g18, x: 18.0}]
output: {gauges_every: 0.01, fields_every: 2.0}

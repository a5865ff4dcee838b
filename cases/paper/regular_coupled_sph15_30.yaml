# The regular wave of the paper's case 6 (Stokes-2 H = 0.1 m, T = 2 s, d = 0.66 m, 40 m
# tank, gauge at 25 m, SPH dx = 0.02) with the SPH only where it is asked for: one FNPF
# domain over the whole tank (0-40 m, a 4 m generation zone, an 8 m absorbing zone at the
# end) and the SPH from 15 to 30 m, open at both ends. Coupling regions 15.0-19.6 m (the
# paper's L_a, L_b) and 25.4-30.0 m: the gauge at 25 m lies in the SPH's own fluid zone.
# The SPH needs no sponge and no end wall, and covers 15 of the 40 m (the paper's case 6:
# 25 m), which is what the wall-time ratio against SPH-only (case 11) is about.
#   tools/wavemetrics.py OUT --gauge g25 --period 2
name: regular_coupled_sph15_30
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 40.0, nx: 1836, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 32.0, x_max: 40.0, kind: absorb}
  solver: {tolerance: 1.0e-8, max_iterations: 50}
  time_step: 0.01
sph:
  x_min: 15.0
  x_max: 30.0
  dx: 0.02
  kernel: gaussian   # the paper's; Wendland C2 at h = 1.33 dx loses 4 %/m of H (docs/validation.md)
coupling:
  source: fnpf
  regions: [{x_min: 15.0, x_max: 19.6}, {x_min: 25.4, x_max: 30.0}]
  # the FNPF under the SPH's fluid zone (19.6-25.4 m) relaxed toward the SPH, each zone to
  # 22.5 m: left free between two coupling regions it ran dry at 25.3 m after 21.3 s
  feedback_over: sph
gauges: [{name: g8, x: 8.0}, {name: g15, x: 15.0}, {name: g17, x: 17.0}, {name: g20, x: 20.0},
         {name: g25, x: 25.0}, {name: g28, x: 28.0}, {name: g35, x: 35.0}]
output: {gauges_every: 0.01, fields_every: 2.0}

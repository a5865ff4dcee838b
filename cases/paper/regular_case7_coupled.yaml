# The paper's regular case 7 (Zhu et al. 2023, Table 1; docs/design.md §6): the coupled flume.
# 40 m tank, d = 0.66 m, second-order Stokes waves H = 0.1 m, T = 2.0 s generated in a 4 m
# relaxation zone of the FNPF (0-19.6 m, 900 x 10); the SPH from 15 m (dx = 0.005 m) to the
# wall at 40 m with a 5 m sponge; coupling region L_a = 15.0 m, L_b = 19.6 m. The paper
# reports MAE_a / MAE_p at x = 25 m in Table 1:
#   tools/wavemetrics.py OUT --gauge g25 --period 2
# The FNPF runs at its own dt (multi-rate); --set fnpf.time_step=same gives the paper's
# one dt for both models (P13).
# Beyond the paper's layout (its FNPF ends at L_b): the FNPF goes on 6 m past L_b into an
# absorbing zone, so no end wall reflects the FNPF's own wave back into the coupling region
# (with the wall at L_b the zone's wave came out a third too high; docs/validation.md).
name: regular_case7_coupled
water_depth: 0.66
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 25.6, nx: 1175, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 19.6, x_max: 25.6, kind: absorb}  # beyond L_b: no wall for the FNPF to reflect
  solver: {tolerance: 1.0e-8, max_iterations: 50}
  time_step: 0.01
  filter: {every: 1}  # Savitzky-Golay: keeps the L_b junction stable (case 6; docs/theory.md)
sph:
  x_min: 15.0
  x_max: 40.0
  dx: 0.005
  kernel: gaussian   # the paper's; Wendland C2 at h = 1.33 dx loses 4 %/m of H (docs/validation.md)
  damping_zones: [{x_min: 35.0, x_max: 40.0}]
coupling:
  source: fnpf
  regions: [{x_min: 15.0, x_max: 19.6}]
gauges: [{name: g8, x: 8.0}, {name: g15, x: 15.0}, {name: g17, x: 17.0}, {name: g20, x: 20.0},
         {name: g25, x: 25.0}, {name: g30, x: 30.0}]
output: {gauges_every: 0.01, fields_every: 1.0}

# Two-way coupling (issue 5): waves generated in the FNPF (0-10 m) run into the SPH (8-11 m)
# and reflect off the wall at 11 m; the reflected waves travel back out through the
# coupling region (8.0-10.0 m) into the FNPF, where the partial standing wave at the gauges
# 5-6.5 m must match the FNPF-only run with the same wall (two_way_wall_fnpf.yaml) within
# 5 % of H. The generation zone absorbs what comes back (it relaxes to the incident wave).
#   tools/two_way_compare.py OUT_COUPLED OUT_FNPF --height 0.05
# The FNPF goes on past L_b = 10 m into an absorbing zone (10-16 m, a numerical sponge the
# SPH never sees: the SPH ends in its own wall at 11 m), so the FNPF's end wall reflects
# nothing; the tank reaches 16 m only to hold it.
name: two_way_wall_coupled
water_depth: 0.66
tank: {x_min: 0.0, x_max: 16.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: linear, height: 0.05, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 16.0, nx: 736, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 10.0, x_max: 16.0, kind: absorb}
  time_step: 0.01
sph:
  x_min: 8.0
  x_max: 11.0
  dx: 0.02
  kernel: wendland_c2
coupling:
  source: fnpf
  regions: [{x_min: 8.0, x_max: 10.0}]
gauges: [{name: g5, x: 5.0}, {name: g5.5, x: 5.5}, {name: g6, x: 6.0}, {name: g6.5, x: 6.5},
         {name: g9, x: 9.0}, {name: g10.5, x: 10.5}]
output: {gauges_every: 0.01, fields_every: 2.0}

# Two-way coupling: waves generated in the FNPF (0-11 m) run into the SPH (8-11 m)
# and reflect off the wall at 11 m; the reflected waves travel back out through the
# coupling region (8.0-10.0 m) into the FNPF, where the partial standing wave at the gauges
# 5-6.5 m must match the FNPF-only run with the same wall (two_way_wall_fnpf.yaml) within
# 5 % of H. The generation zone absorbs what comes back (it relaxes to the incident wave).
#   tools/two_way_compare.py OUT_COUPLED OUT_FNPF --height 0.05
#   tools/wavemetrics.py OUT --reflection --gauges g5,g5.5,g6,g6.5 --window 18 30 --depth 0.66 --period 2
# With feedback_over: sph the FNPF is relaxed toward the SPH over the SPH's fluid zone too
# (10-11 m), so that it holds the reflected wave before that reaches the coupling region;
# the FNPF then ends at the SPH's wall, as the FNPF-only flume does (docs/theory.md).
name: two_way_wall_coupled
water_depth: 0.66
tank: {x_min: 0.0, x_max: 11.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: linear, height: 0.05, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 11.0, nx: 506, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
  time_step: 0.01
sph:
  x_min: 8.0
  x_max: 11.0
  dx: 0.02
  kernel: gaussian
  surface_reading: volume
coupling:
  source: fnpf
  regions: [{x_min: 8.0, x_max: 10.0}]
  feedback_over: sph
  # the FNPF under the SPH is a closed tank (walls, no absorbing zone): it returns the
  # waves' mass transport itself. With the return current on, the current came to
  # 6.7 mm/s against that closed FNPF and the heights moved 0.2-2.9 % of H further from
  # FNPF-only's (docs/validation.md)
  return_current: false
gauges: [{name: g5, x: 5.0}, {name: g5.5, x: 5.5}, {name: g6, x: 6.0}, {name: g6.5, x: 6.5},
         {name: g9, x: 9.0}, {name: g10.5, x: 10.5}]
output: {gauges_every: 0.01, fields_every: 2.0}

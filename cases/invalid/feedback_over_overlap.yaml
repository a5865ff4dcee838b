# The two-way wall case (cases/verification/two_way_wall_coupled.yaml), one mistake: with feedback_over: sph an FNPF absorbing zone lies where the coupling zone extends.
name: feedback_over_overlap
water_depth: 0.66
tank: {x_min: 0.0, x_max: 11.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: linear, height: 0.05, period: 2.0, x_ref: 0.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 11.0, nx: 506, nz: 10, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 9.5, x_max: 11.0, kind: absorb}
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

# Regular waves over a submerged bar (Beji & Battjes 1993; Luth et al. 1994, case A), the
# paper's coupled layout (Zhu et al. 2023, §5.2): FNPF 0-9 m and 20-40 m around the SPH
# (each going on 5.5 m past its L_b into an absorbing zone, as in the regular cases)
# (6.65-22.35 m here: the SPH domain starts and ends at its coupling regions), coupling
# regions 6.65-9 m and 20-22.35 m. T = 2.02 s, depth 0.4 m, bar crest at z = -0.1 m; the
# generated height as in bar_T202_fnpf.yaml. Compare gauges 4-11 with the measurements
# and with the FNPF-only run:
#   /usr/bin/python3 tools/bar_compare.py OUT --label coupled --other OUT_FNPF --other-label FNPF
name: bar_T202_coupled
bathymetry:
  points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [40.0, -0.4]]
  smoothing: 0.05
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 40.0, dt: auto, cfl: 0.25}
waves: {type: stream_function, height: 0.021, period: 2.02, ramp_time: 4.04}
fnpf:
  domains:
    - {x_min: 0.0, x_max: 14.5, nx: 581, nz: 12, sides: walls}
    - {x_min: 14.5, x_max: 40.0, nx: 1021, nz: 12, sides: walls}
  order: 6
  sigma: clustered
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 9.0, x_max: 14.5, kind: absorb}  # beyond L_b = 9: no end wall to reflect
    - {x_min: 14.5, x_max: 20.0, kind: absorb}  # before L_b = 20, the same
    - {x_min: 32.0, x_max: 40.0, kind: absorb}
  time_step: 0.01
sph:
  x_min: 6.65
  x_max: 22.35
  dx: 0.02
  kernel: wendland_c2
coupling:
  source: fnpf
  regions: [{x_min: 6.65, x_max: 9.0}, {x_min: 20.0, x_max: 22.35}]
gauges:
  - {name: g4, x: 10.5}
  - {name: g5, x: 12.5}
  - {name: g6, x: 13.5}
  - {name: g7, x: 14.5}
  - {name: g8, x: 15.7}
  - {name: g9, x: 17.3}
  - {name: g10, x: 19.0}
  - {name: g11, x: 21.0}
output: {gauges_every: 0.02, fields_every: 2.0}

# Regular waves over a submerged bar (Beji & Battjes 1993; Luth et al. 1994, case A):
# T = 2.02 s, incident height about 0.02 m, depth 0.4 m, bar crest at z = -0.1 m.
# FNPF only; compare gauges 4-11 with ../shared/data/luth1994_bar/:
#   /usr/bin/python3 tools/bar_compare.py OUT
# The generated height is tuned so that gauge 4 (before the crest) matches the measured
# height, the usual practice with this data set (its README).
name: bar_T202_fnpf
bathymetry:
  points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [36.0, -0.4]]
  smoothing: 0.05
tank: {x_min: 0.0, x_max: 36.0}
time: {end: 40.0, dt: 0.02}
waves: {type: stream_function, height: 0.021, period: 2.02, ramp_time: 4.04}
fnpf:
  domains: [{x_min: 0.0, x_max: 36.0, nx: 1441, nz: 12}]
  order: 6
  sigma: clustered
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 28.0, x_max: 36.0, kind: absorb}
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

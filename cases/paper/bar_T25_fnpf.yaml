# The paper's bar case (Zhu et al. 2023, §5.2) with the FNPF alone, the reference for
# bar_T25_H022_coupled.yaml and (--set waves.height=0.042) bar_T25_H042_coupled.yaml:
# T = 2.5 s, H = 0.022 m, depth 0.4 m, bar crest at z = -0.1 m, 40 m tank with an 8 m
# absorbing zone. At H = 0.042 the wave spills on the bar, which potential flow cannot
# represent: the paper's Fig. 17 shows OceanWave3D departing from the measurements there.
name: bar_T25_fnpf
bathymetry:
  points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [40.0, -0.4]]
  smoothing: 0.05
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: 0.02}
waves: {type: stream_function, height: 0.022, period: 2.5, ramp_time: 5.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 40.0, nx: 1601, nz: 12}]
  order: 6
  sigma: clustered
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 32.0, x_max: 40.0, kind: absorb}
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

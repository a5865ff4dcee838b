# The paper's bar case (Zhu et al. 2023, §5.2, Figs. 15-19): T = 2.5 s, H = 0.042 m, spilling on the bar's lee side (the paper's Fig. 17).
# The coupled layout of bar_T202_coupled.yaml: FNPF 0-9 m and 20-40 m (each with an
# absorbing tail past L_b), SPH 6.65-22.35 m,
# coupling regions 6.65-9 m and 20-22.35 m. The gauges are those of the Luth et al. data
# (the paper's WG1-WG4 sit among them; their positions are only in its Fig. 15). Compare
# with the FNPF-only run (bar_T25_fnpf.yaml --set waves.height=0.042):
#   /usr/bin/python3 tools/two_way_compare.py OUT OUT_FNPF --height 0.042 --window 20 30
name: bar_T25_H042_coupled
bathymetry:
  points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [40.0, -0.4]]
  smoothing: 0.05
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stream_function, height: 0.042, period: 2.5, ramp_time: 5.0}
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

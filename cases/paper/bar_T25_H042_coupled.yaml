# The paper's bar case (Zhu et al. 2023, §5.2, Figs. 15-19): T = 2.5 s, H = 0.042 m,
# spilling past the crest (the paper's Fig. 17).
# Layout: the paper's (FNPF 0-9 m and 20-40 m, SPH 6-23 m, coupling 6.65-9 m and
# 20-22.35 m) has its left coupling region on the bar's 1:20 slope, where our open
# boundary (which fills its open zone from one bed level) blew up at the bed; a case check
# now asks for flat bed there. So the left region moves onto the flat bed before the bar,
# 3.65-6.0 m (the paper's 2.35 m length), with a 3 m generation zone; the right one is the
# paper's. SPH 3.65-22.35 m (it starts and ends at its regions). Each FNPF domain goes on
# past its L_b into an absorbing zone (no end wall to reflect, as in the regular cases):
# FNPF 0-12 m and 14.5-40 m.
# The gauges are those of the Luth et al. data (the paper's WG1-WG4 sit among them; their
# positions are only in its Fig. 15). Compare with the FNPF-only run
# (bar_T25_fnpf.yaml --set waves.height=0.042):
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
    - {x_min: 0.0, x_max: 12.0, nx: 481, nz: 12, sides: walls}
    - {x_min: 14.5, x_max: 40.0, nx: 1021, nz: 12, sides: walls}
  order: 6
  sigma: clustered
  relaxation_zones:
    - {x_min: 0.0, x_max: 3.0, kind: generate}
    - {x_min: 6.0, x_max: 12.0, kind: absorb}  # beyond L_b = 6: no end wall to reflect
    - {x_min: 14.5, x_max: 20.0, kind: absorb}  # before L_b = 20, the same
    - {x_min: 32.0, x_max: 40.0, kind: absorb}
  time_step: 0.01
sph:
  x_min: 3.65
  x_max: 22.35
  dx: 0.02
  kernel: gaussian   # the paper's; Wendland C2 at h = 1.33 dx loses 4 %/m of H (docs/validation.md)
coupling:
  source: fnpf
  regions: [{x_min: 3.65, x_max: 6.0}, {x_min: 20.0, x_max: 22.35}]
  # (P21) on w as well as u_x (beyond the paper; off by default): the paper's Fig. 18 is
  # this case's interface pressure, and with it the left open interface's noise falls from
  # 7 x to 2.6-3.2 x the interior, the fluid side's; it costs gauge 6 (on the crest) 5 % of
  # H against FNPF-only (docs/validation.md)
  relax_w: true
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

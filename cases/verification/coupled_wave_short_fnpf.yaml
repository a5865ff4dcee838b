# coupled_wave_short.yaml without the SPH: the FNPF alone carries the wave to g6.
name: coupled_wave_short_fnpf
water_depth: 0.4
tank: {x_min: 0.0, x_max: 8.5}
time: {end: 7.0, dt: 0.01}
waves: {type: linear, height: 0.04, period: 1.2, x_ref: 0.0, ramp_time: 1.2}
fnpf:
  domains: [{x_min: 0.0, x_max: 8.5, nx: 341, nz: 8, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 2.0, kind: generate}
    - {x_min: 5.5, x_max: 8.5, kind: absorb}
gauges: [{name: g2.5, x: 2.5}, {name: g5, x: 5.0}]
output: {gauges_every: 0.01}

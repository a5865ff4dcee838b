# The paper's core claim in seconds: a wave made in the FNPF crosses the coupling region
# into the SPH and arrives at a gauge past the region as the FNPF alone carries it there.
# 0.4 m deep flume, linear waves H = 0.04 m, T = 1.2 s (L = 1.9 m, kh = 1.3), generated in
# 0-2 m; FNPF 0-8.5 m with an absorbing zone from 5.5 m; the SPH from 3 m to the wall at
# 7 m (dx = 0.025, H/dx = 1.6) with a sponge from 5.5 m; coupling region 3-4.5 m. Gauge g5
# is 0.5 m past L_b; coupled_wave_short_fnpf.yaml is the same flume without the SPH. A
# test in make test (Coupled.WaveCrossesTheCouplingRegionAsInTheFnpf) runs both to 7 s.
#   tools/wavemetrics.py OUT --gauge g5 --period 1.2 --window 4.6 7 --reference OUT_FNPF
name: coupled_wave_short
water_depth: 0.4
tank: {x_min: 0.0, x_max: 8.5}
time: {end: 7.0, dt: auto, cfl: 0.25}
waves: {type: linear, height: 0.04, period: 1.2, x_ref: 0.0, ramp_time: 1.2}
fnpf:
  domains: [{x_min: 0.0, x_max: 8.5, nx: 341, nz: 8, sides: walls}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 2.0, kind: generate}
    - {x_min: 5.5, x_max: 8.5, kind: absorb}
  time_step: 0.01
sph:
  x_min: 3.0
  x_max: 7.0
  dx: 0.025
  kernel: gaussian
  damping_zones: [{x_min: 5.5, x_max: 7.0}]
coupling:
  source: fnpf
  regions: [{x_min: 3.0, x_max: 4.5}]
gauges: [{name: g2.5, x: 2.5}, {name: g5, x: 5.0}]
output: {gauges_every: 0.01}

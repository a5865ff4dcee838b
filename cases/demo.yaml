# hywave demo: a coarse coupled flume. Second-order Stokes waves H = 0.1 m, T = 2 s in
# 0.66 m of water are generated in the FNPF (0-19 m) and enter the SPH (10-19.9 m) through
# the coupling region 10-13 m; the SPH ends in a 4 m sponge and a wall. Past L_b = 13 m the
# FNPF runs into an absorbing zone, so its own end wall reflects nothing back. SPH waves this
# coarse (H/dx = 3) lose height quickly: the demo shows the machinery, the validation
# cases (cases/paper/) the accuracy. `make demo` runs it and plots the gauges against
# theory (out/demo/gauges.png); fields for ParaView in out/demo/fields/ (sph.pvd, fnpf.pvd).
name: demo
water_depth: 0.66
tank: {x_min: 0.0, x_max: 19.9}
time: {end: 20.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.1, period: 2.0, ramp_time: 4.0}
fnpf:
  domains: [{x_min: 0.0, x_max: 19.0, nx: 381, nz: 8}]
  order: 6
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 13.0, x_max: 19.0, kind: absorb}
  time_step: 0.02
sph:
  x_min: 10.0
  x_max: 19.9
  dx: 0.033
  kernel: wendland_c2
  damping_zones: [{x_min: 16.0, x_max: 19.9}]
coupling:
  source: fnpf
  regions: [{x_min: 10.0, x_max: 13.0}]
gauges:
  - {name: g6, x: 6.0}
  - {name: g9, x: 9.0}
  - {name: g12, x: 12.0}
  - {name: g14, x: 14.0}
output: {gauges_every: 0.02, fields_every: 1.0}

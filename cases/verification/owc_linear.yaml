# A thin-walled OWC at the end of an SPH flume, for the linear check against
# tools/owc_linear.py (Evans & Porter 1995): water depth h = 0.5 m, a lip 0.03 m (3 dx)
# thick with draft a = 0.13 m at x = 5.00-5.03 m (its faces on the SPH lattice's lines), a
# chamber of width b = 0.5 m closed by the tank's end wall at x = 5.53 m, a linear PTO
# K = 3200 Pa s/m^2 (near the theory's K_opt at its peak, kh = 1.26). A linear piston wave
# of kA = 0.03 at kh = 1.276 (T = 1.358 s, H = 0.0235 m); other kh with
# --set waves.period=T (and the height for kA).
# The capture-width ratio is the mean of chamber.csv's power over the incident energy
# flux rho g A^2 c_g / 2, with A from the gauges at 1.5-2.4 m, which separate incident and
# reflected waves: tools/owc_capture.py RUN --window 10 16 (docs/validation/owc_linear.md).
name: owc_linear
water_depth: 0.5
tank: {x_min: 0.0, x_max: 5.53}
time: {end: 20.0}
waves: {type: linear, height: 0.0235, period: 1.358, ramp_time: 2.7}
sph:
  x_min: 0.0
  x_max: 5.53
  dx: 0.01
  kernel: gaussian
  wave_maker: {type: piston, x: 0.0}
structures:
  - {name: lip, polygon: [[5.0, -0.13], [5.03, -0.13], [5.03, 0.2], [5.0, 0.2]]}
chambers:
  - {name: owc, x_min: 5.03, x_max: 5.53, ceiling: 0.2, pto: {type: linear, coefficient: 3200}}
gauges:
  - {name: r1, x: 1.5}
  - {name: r2, x: 1.8}
  - {name: r3, x: 2.1}
  - {name: r4, x: 2.4}
  - {name: front, x: 4.8}
  - {name: ru1, x: 5.15}
  - {name: ru2, x: 5.4}
output: {gauges_every: 0.01, fields_every: 1.0}

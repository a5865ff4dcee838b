# The bar case's left open end alone (docs/validation.md, "Open interface noise"):
# stream-function waves T = 2.5 s, H = 0.042 m from theory in 0.4 m of water enter the SPH
# (3.65-10.01 m, dx = 0.02, Gaussian kernel) through the relaxation zone 3.65-6.0 m; a
# 2 m sponge and a wall at the far end. 20 s in about 7 minutes on one thread. The
# pressure noise at the open interface (x = 3.65 m) against the interior (7 m), per field
# snapshot, for each coupling.open_fit:
#   tools/open_interfaces.py OUT --interfaces 3.65,6.0 --interior 7.0 --h 0.0266 --depth 0.4 --time 16
#   hywave run cases/verification/open_interface_noise.yaml --set coupling.open_fit=shepard
name: open_interface_noise
water_depth: 0.4
tank: {x_min: 0.0, x_max: 12.0}
time: {end: 20.0, dt: auto, cfl: 0.25}
waves: {type: stream_function, height: 0.042, period: 2.5, ramp_time: 5.0}
sph:
  x_min: 3.65
  x_max: 10.01
  dx: 0.02
  kernel: gaussian
  damping_zones: [{x_min: 8.0, x_max: 10.01}]
coupling:
  source: theory
  regions: [{x_min: 3.65, x_max: 6.0}]
gauges: [{name: g5, x: 5.0}, {name: g7, x: 7.0}]
output: {gauges_every: 0.02, fields_every: 2.0}

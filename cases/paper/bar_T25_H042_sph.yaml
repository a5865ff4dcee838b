# The paper's bar (§5.2: Beji & Battjes' submerged bar, T = 2.5 s, H = 0.042 m, spilling past
# the crest) in the SPH alone, for the strips' load balancing under mpirun (docs/parallel.md):
# a second-order piston at x = 0, the bar's bed, a damping zone over the last 5 m. The
# breaking over the crest and the waves' arrival make the load move along the flume.
#   mpirun -np 3 --oversubscribe --bind-to none build/hywave run cases/paper/bar_T25_H042_sph.yaml --threads 1
#   /usr/bin/python3 tools/load_balance.py out/bar_T25_H042_sph
name: bar_T25_H042_sph
bathymetry:
  points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [40.0, -0.4]]
  smoothing: 0.05
tank: {x_min: 0.0, x_max: 28.0}
time: {end: 30.0, dt: auto, cfl: 0.25}
waves: {type: stokes2, height: 0.042, period: 2.5, ramp_time: 5.0}
sph:
  x_min: 0.0
  x_max: 28.0
  dx: 0.02
  kernel: gaussian
  damping_zones: [{x_min: 23.0, x_max: 28.0}]
  wave_maker: {type: piston, x: 0.0, order: 2}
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

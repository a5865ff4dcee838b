# A uniform current of 0.1 m/s entering through the left open boundary and leaving through
# the right one: SPH domain [1, 5] m, 0.5 m deep, relaxation zones 1-2 m and
# 4-5 m. Mass in the domain steady within 0.5 %, ledger error <= 0.1 %, velocity profile
# uniform within 2 % away from the bed (free slip: no boundary layer to speak of).
name: open_uniform_current
water_depth: 0.5
tank: {x_min: 0.0, x_max: 6.0}
time: {end: 20.0, dt: auto, cfl: 0.25}
sph: {x_min: 1.0, x_max: 5.0, dx: 0.025, kernel: gaussian}
coupling:
  source: current
  current: 0.1
  ramp_time: 2.0
  regions: [{x_min: 1.0, x_max: 2.0}, {x_min: 4.0, x_max: 5.0}]
gauges: [{name: g_in, x: 1.5}, {name: g_mid, x: 3.0}, {name: g_out, x: 4.5}]
probes:
  - {name: u_bed, x: 3.0, z: -0.45}
  - {name: u_low, x: 3.0, z: -0.35}
  - {name: u_mid, x: 3.0, z: -0.25}
  - {name: u_high, x: 3.0, z: -0.15}
  - {name: u_top, x: 3.0, z: -0.05}
output: {gauges_every: 0.05, fields_every: 5.0}

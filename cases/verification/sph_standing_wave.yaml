# SPH standing wave (Antuono et al. 2011): a tank 1 m long, 0.5 m deep, with the first
# sloshing mode eta = A cos(pi x / 1 m) (wavelength 2 m, kh = pi/2), A = 0.04 m
# (kA = 0.126, four particle spacings at dx = 0.01: at A = 0.01 m and dx = 0.02 the
# surface could not resolve the mode), started from rest. Linear theory:
# T = 2 pi / sqrt(g k tanh kh) = 1.1818 s. The amplitude decays through the artificial
# viscosity, nu = alpha h c0 / 8.
name: sph_standing_wave
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 10.0, dt: auto, cfl: 0.25}
initial: {type: standing_wave, amplitude: 0.04, wavelength: 2.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.01, kernel: gaussian}
gauges: [{name: g_left, x: 0.03}, {name: g_right, x: 0.97}]
output: {gauges_every: 0.01, fields_every: 0.5}

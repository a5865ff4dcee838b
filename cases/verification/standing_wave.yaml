# Linear standing wave in a closed tank of one wavelength, kh = 1 (h = 1 m, L = 2 pi m).
# eta(x, 0) = A cos(2 pi x / L), phi = 0; the period must match omega^2 = g k tanh(kh):
# T = 2.298707 s. 32 points per wavelength, 10 sigma levels, default order (6).
name: standing_wave
water_depth: 1.0
tank: {x_min: 0.0, x_max: 6.283185307179586}
time: {end: 11.5, dt: 0.0143669}
initial: {type: standing_wave, amplitude: 0.001, wavelength: 6.283185307179586}
fnpf:
  domains: [{x_min: 0.0, x_max: 6.283185307179586, nx: 33, nz: 10, sides: walls}]
  solver: {tolerance: 1.0e-12}
gauges: [{name: g0, x: 0.0}, {name: gq, x: 1.5707963}]
output: {gauges_every: 0.0143669}

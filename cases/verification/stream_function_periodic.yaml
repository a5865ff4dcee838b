# A steep nonlinear wave in a periodic domain of one wavelength: Fenton's stream-function
# wave at kh = 1 (d = 1 m, L = 2 pi m) with H at half the breaking height (H/L = 0.0495).
# T is chosen so that the nonlinear wavelength is exactly 2 pi m. After 20 periods the
# profile must still be eta_exact(x - c t) within 1 % of H (tests/test_fnpf_nonlinear.cpp
# runs the same configuration through the library).
name: stream_function_periodic
water_depth: 1.0
tank: {x_min: 0.0, x_max: 6.283185307180}
time: {end: 44.732425354, dt: 0.046596276}     # 20 T, T / 48
initial: {type: waves}
waves: {type: stream_function, height: 0.3111702830, period: 2.2366212677, order: 24}
fnpf:
  domains: [{x_min: 0.0, x_max: 6.283185307180, nx: 48, nz: 12, sides: periodic}]
  order: 6
  sigma: clustered
  solver: {tolerance: 1.0e-10}
gauges: [{name: g0, x: 0.0}, {name: g_half, x: 3.14159265359}]
output: {gauges_every: 0.046596276, fields_every: 2.2366212677}

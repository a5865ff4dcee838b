// FNPF against an exact nonlinear solution: a stream-function wave (Fenton) of half the
// breaking height at kh = 1 travels through a periodic domain of one wavelength; after 20
// periods its profile must still match eta_exact(x - c t) within 1 % of H.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fnpf/tank.hpp"
#include "waves/stream_function_wave.hpp"

using namespace hywave;

namespace {

// The period that gives a stream-function wave of height H the nonlinear wavenumber k
// (secant iteration on T).
waves::StreamFunctionWave wave_with_wavenumber(double k, double d, double g, double H_over_Hb) {
  double T0 = 2 * M_PI / std::sqrt(g * k * std::tanh(k * d)), T1 = 1.02 * T0;
  auto kerr = [&](double T) {
    const double H = H_over_Hb * waves::breaking_height(T, d, g);
    return waves::StreamFunctionWave(H, T, d, g, 0.0, 24).wavenumber() - k;
  };
  double f0 = kerr(T0), f1 = kerr(T1);
  for (int it = 0; it < 20 && std::abs(f1) > 1e-13 * k; ++it) {
    const double T2 = T1 - f1 * (T1 - T0) / (f1 - f0);
    T0 = T1, f0 = f1, T1 = T2, f1 = kerr(T1);
  }
  return waves::StreamFunctionWave(H_over_Hb * waves::breaking_height(T1, d, g), T1, d, g, 0.0, 24);
}

struct Drift {
  double max_error_over_H;
  double steepness;
};

Drift run_periods(int periods, int nx, int nz, int steps_per_period) {
  const double g = 9.81, d = 1.0, k = 1.0;
  const waves::StreamFunctionWave wave = wave_with_wavenumber(k, d, g, 0.5);
  const double L = 2 * M_PI / wave.wavenumber(), T = wave.period(), c = wave.phase_speed();
  fnpf::TankConfig cfg;
  cfg.x_min = 0;
  cfg.x_max = L;
  cfg.nx = nx;
  cfg.nz = nz;
  cfg.periodic = true;
  cfg.order = 6;
  cfg.clustered = true;
  cfg.gravity = g;
  cfg.solver.tolerance = 1e-10;
  fnpf::Tank tank(cfg, [d](double) { return d; }, 0.0);
  std::vector<double> eta(nx), phi(nx);
  for (int i = 0; i < nx; ++i) {
    const double x = tank.grid().x(i);
    eta[i] = wave.eta(x, 0.0);
    phi[i] = wave.potential(x, eta[i], 0.0);
  }
  tank.set_state(eta, phi);
  const double dt = T / steps_per_period;
  double t = 0;
  for (int n = 0; n < periods * steps_per_period; ++n) {
    tank.step(t, dt);
    t = (n + 1) * dt;
  }
  double err = 0;
  for (int i = 0; i < nx; ++i) {
    const double x = tank.grid().x(i);
    // eta_exact(x - c t): the steady profile carried at the phase speed
    err = std::max(err, std::abs(tank.eta()[i] - wave.eta(x - c * t, 0.0)));
  }
  return {err / wave.height(), wave.height() / L};
}

}  // namespace

TEST(StreamFunctionWave, KeepsItsShapeOverTwentyPeriodsInAPeriodicDomain) {
  const Drift r = run_periods(20, 48, 12, 48);
  std::printf("stream-function wave H/L = %.4f: max |eta - exact| / H after 20 periods = %.3e\n",
              r.steepness, r.max_error_over_H);
  EXPECT_GT(r.steepness, 0.04);  // a genuinely nonlinear wave (H/L at half breaking, kh = 1)
  EXPECT_LT(r.max_error_over_H, 0.01);
}

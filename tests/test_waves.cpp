// Wave theories: dispersion, field consistency (u = grad phi, Laplace), the exact free-surface
// conditions, stream function against Stokes theory and Fenton's published solution, JONSWAP
// discretisation, phase convention and input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "waves/jonswap_wave.hpp"
#include "waves/linear_wave.hpp"
#include "waves/stokes2_wave.hpp"
#include "waves/stream_function_wave.hpp"
#include "waves/wave_theory.hpp"

namespace hw = hywave::waves;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.81;

// 4th-order central differences.
double d1(const std::function<double(double)>& f, double x, double h) {
  return (-f(x + 2 * h) + 8 * f(x + h) - 8 * f(x - h) + f(x - 2 * h)) / (12 * h);
}
double d2(const std::function<double(double)>& f, double x, double h) {
  return (-f(x + 2 * h) + 16 * f(x + h) - 30 * f(x) + 16 * f(x - h) - f(x - 2 * h)) / (12 * h * h);
}

// Period of the linear wave with k d = kd.
double period_for_kd(double kd, double d) {
  const double k = kd / d;
  return 2 * kPi / std::sqrt(kG * k * std::tanh(kd));
}

hw::WaveType wave_type(const std::string& name) {
  for (auto t : {hw::WaveType::linear, hw::WaveType::stokes2, hw::WaveType::stream_function, hw::WaveType::jonswap})
    if (name == hw::to_string(t)) return t;
  throw std::invalid_argument("no wave type " + name);
}

hw::WaveParams regular(const std::string& type, double H, double T, double x_ref = 0.0) {
  hw::WaveParams p;
  p.type = wave_type(type);
  p.height = H;
  p.period = T;
  p.x_ref = x_ref;
  return p;
}

hw::WaveParams jonswap(double hs, double tp, unsigned long long seed = 7, int n = 256) {
  hw::WaveParams p;
  p.type = hw::WaveType::jonswap;
  p.hs = hs;
  p.tp = tp;
  p.seed = seed;
  p.components = n;
  return p;
}

// A moderately steep wave in intermediate depth, k d = 1.5, H/L = 0.03, and a JONSWAP sea.
constexpr double kDepth = 10.0;
const double kT = period_for_kd(1.5, kDepth);
const double kL = 2 * kPi * kDepth / 1.5;
const double kH = 0.03 * kL;

struct Case {
  std::string label;
  std::unique_ptr<hw::WaveTheory> wave;
  double length_scale;    // shortest relevant wavelength / (2 pi), for FD steps
  double velocity_scale;  // typical particle velocity
};

std::vector<Case> all_theories() {
  std::vector<Case> c;
  const double k = 1.5 / kDepth, om = 2 * kPi / kT;
  const double v = om * kH / 2 / std::tanh(1.5);  // linear crest velocity
  c.push_back({"linear", hw::make_wave_theory(regular("linear", kH, kT, 2.0), kDepth, kG), 1 / k, v});
  c.push_back({"stokes2", hw::make_wave_theory(regular("stokes2", kH, kT, 2.0), kDepth, kG), 1 / k, v});
  c.push_back({"stream_function", hw::make_wave_theory(regular("stream_function", kH, kT, 2.0), kDepth, kG),
               1 / k, v});
  // JONSWAP: shortest component at 3 f_p (deep water there: k ~ 9 k_p).
  const double tp = kT, kmax = std::pow(3 * 2 * kPi / tp, 2) / kG;
  c.push_back({"jonswap", hw::make_wave_theory(jonswap(0.5 * kH, tp), kDepth, kG), 1 / kmax, v});
  return c;
}

// Sample points (x, t) spread over a wavelength and a period.
std::vector<std::pair<double, double>> samples(double L, double T, int n) {
  std::vector<std::pair<double, double>> s;
  for (int i = 0; i < n; ++i) s.push_back({L * (0.037 + 0.61803 * i), T * (0.11 + 0.3819 * i)});
  return s;
}

struct SurfaceResiduals {
  double kinematic = 0.0, dynamic = 0.0, dynamic_mean = 0.0;  // max |.| and mean over samples
};

// Exact free-surface conditions at z = eta, by finite differences of eta() and potential():
//   kinematic  eta_t + u eta_x - w = 0
//   dynamic    d phi_s/dt + g eta + phi_s,x^2/2 - w^2 (1 + eta_x^2)/2 = 0,  phi_s = phi(x, eta, t).
// Made dimensionless with c = omega/k (kinematic) and g/k (dynamic): O((kH)^n) for an n-th
// order theory.
SurfaceResiduals surface_residuals(const hw::WaveTheory& w, double k, double omega,
                                   const std::vector<std::pair<double, double>>& pts) {
  const double hx = 2e-3 / k, ht = 2e-3 / omega;
  SurfaceResiduals r;
  for (auto [x, t] : pts) {
    const double eta = w.eta(x, t);
    const double eta_x = d1([&](double s) { return w.eta(s, t); }, x, hx);
    const double eta_t = d1([&](double s) { return w.eta(x, s); }, t, ht);
    const auto phis = [&](double xs, double ts) { return w.potential(xs, w.eta(xs, ts), ts); };
    const double phis_x = d1([&](double s) { return phis(s, t); }, x, hx);
    const double phis_t = d1([&](double s) { return phis(x, s); }, t, ht);
    const hw::Velocity v = w.velocity(x, eta, t);
    const double kin = (eta_t + v.u * eta_x - v.w) / (omega / k);
    const double dyn = (phis_t + kG * eta + 0.5 * phis_x * phis_x -
                        0.5 * v.w * v.w * (1 + eta_x * eta_x)) / (kG / k);
    r.kinematic = std::max(r.kinematic, std::abs(kin));
    r.dynamic = std::max(r.dynamic, std::abs(dyn));
    r.dynamic_mean += dyn / pts.size();
  }
  return r;
}

// Evenly spaced points over one wavelength at t = 0 (for period means).
std::vector<std::pair<double, double>> one_wavelength(double L, int n) {
  std::vector<std::pair<double, double>> s;
  for (int i = 0; i < n; ++i) s.push_back({L * i / n, 0.0});
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
TEST(Dispersion, ResidualAtRoundOffFromShallowToDeep) {
  const double d = 3.7;
  double worst = 0.0, worst_k = 0.0;
  for (int i = 0; i <= 80; ++i) {
    const double kd = 0.05 * std::pow(10.0 / 0.05, i / 80.0);
    const double k_true = kd / d;
    const double omega = std::sqrt(kG * k_true * std::tanh(kd));
    const double k = hw::wavenumber(omega, d, kG);
    worst = std::max(worst, std::abs(kG * k * std::tanh(k * d) - omega * omega) / (omega * omega));
    worst_k = std::max(worst_k, std::abs(k - k_true) / k_true);
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE(worst_k, 1e-12);
  // Limits: shallow water k = omega / sqrt(g d), deep water k = omega^2 / g.
  EXPECT_NEAR(hw::wavenumber(0.01, 1.0, kG), 0.01 / std::sqrt(kG), 1e-5 * 0.01 / std::sqrt(kG));
  EXPECT_NEAR(hw::wavenumber(10.0, 100.0, kG), 100.0 / kG, 1e-12 * 100.0 / kG);
  EXPECT_THROW(hw::wavenumber(-1.0, 1.0, kG), hywave::ParameterError);
  EXPECT_THROW(hw::wavenumber(1.0, 0.0, kG), hywave::ParameterError);
}

// ---------------------------------------------------------------------------------------------
TEST(WaveFields, VelocityIsGradientOfPotential) {
  for (const Case& c : all_theories()) {
    const hw::WaveTheory& w = *c.wave;
    const double h = 2e-3 * c.length_scale;
    double worst = 0.0;
    for (auto [x, t] : samples(w.wavelength(), w.period(), 6)) {
      // Bed to just below the surface (JONSWAP: below still water, where phi is harmonic).
      const double top = c.label == "jonswap" ? 0.0 : 0.9 * w.eta(x, t);
      for (double s : {0.0, 0.3, 0.7, 1.0}) {
        const double z = -kDepth + 2 * h + s * (top + kDepth - 4 * h);
        const hw::Velocity v = w.velocity(x, z, t);
        const double ufd = d1([&](double a) { return w.potential(a, z, t); }, x, h);
        const double wfd = d1([&](double a) { return w.potential(x, a, t); }, z, h);
        worst = std::max({worst, std::abs(v.u - ufd), std::abs(v.w - wfd)});
      }
    }
    EXPECT_LE(worst / c.velocity_scale, 1e-8) << c.label;
  }
}

TEST(WaveFields, PotentialSatisfiesLaplace) {
  for (const Case& c : all_theories()) {
    const hw::WaveTheory& w = *c.wave;
    const double h = 5e-3 * c.length_scale;
    double worst = 0.0, scale = 0.0;
    for (auto [x, t] : samples(w.wavelength(), w.period(), 6)) {
      const double top = c.label == "jonswap" ? 0.0 : 0.9 * w.eta(x, t);
      for (double s : {0.0, 0.5, 1.0}) {
        const double z = -kDepth + 2 * h + s * (top + kDepth - 4 * h);
        const double pxx = d2([&](double a) { return w.potential(a, z, t); }, x, h);
        const double pzz = d2([&](double a) { return w.potential(x, a, t); }, z, h);
        worst = std::max(worst, std::abs(pxx + pzz));
        scale = std::max(scale, std::abs(pxx));
      }
    }
    EXPECT_GT(scale, 0.0) << c.label;
    EXPECT_LE(worst / scale, 1e-6) << c.label;
  }
}

// ---------------------------------------------------------------------------------------------
TEST(FreeSurface, StreamFunctionSatisfiesExactConditions) {
  const double k0 = 1.5 / kDepth;
  for (double steep : {0.03, 0.06}) {  // H/L; 0.06 is 60 % of the highest wave here
    const auto w = hw::make_wave_theory(regular("stream_function", steep * kL, kT, 2.0), kDepth, kG);
    const auto r = surface_residuals(*w, k0, 2 * kPi / kT, samples(w->wavelength(), kT, 12));
    EXPECT_LE(r.kinematic, 1e-10) << steep;
    EXPECT_LE(r.dynamic, 1e-10) << steep;
  }
}

TEST(FreeSurface, LinearResidualIsSecondOrder) {
  const double k = 1.5 / kDepth, om = 2 * kPi / kT;
  const auto pts = samples(kL, kT, 12);
  const auto a = surface_residuals(*hw::make_wave_theory(regular("linear", kH, kT), kDepth, kG), k, om, pts);
  const auto b = surface_residuals(*hw::make_wave_theory(regular("linear", kH / 2, kT), kDepth, kG), k, om, pts);
  const double kh2 = std::pow(k * kH, 2);
  EXPECT_LE(a.kinematic, kh2) << "kH = " << k * kH;
  EXPECT_LE(a.dynamic, kh2);
  EXPECT_NEAR(a.kinematic / b.kinematic, 4.0, 0.6);
  EXPECT_NEAR(a.dynamic / b.dynamic, 4.0, 0.6);
}

TEST(FreeSurface, Stokes2ResidualIsThirdOrder) {
  const double k = 1.5 / kDepth, om = 2 * kPi / kT;
  const auto pts = samples(kL, kT, 12);
  const auto a = surface_residuals(*hw::make_wave_theory(regular("stokes2", kH, kT), kDepth, kG), k, om, pts);
  const auto b = surface_residuals(*hw::make_wave_theory(regular("stokes2", kH / 2, kT), kDepth, kG), k, om, pts);
  const auto lin = surface_residuals(*hw::make_wave_theory(regular("linear", kH, kT), kDepth, kG), k, om, pts);
  const double kh3 = std::pow(k * kH, 3);
  EXPECT_LE(a.kinematic, kh3) << "kH = " << k * kH;
  EXPECT_LE(a.dynamic, kh3);
  EXPECT_LT(a.dynamic, 0.3 * lin.dynamic);  // much better than linear theory
  EXPECT_LT(a.kinematic, 0.3 * lin.kinematic);
  // Convergence order: halving H divides the residual by about 2^3.
  EXPECT_NEAR(a.kinematic / b.kinematic, 8.0, 1.5);
  EXPECT_NEAR(a.dynamic / b.dynamic, 8.0, 1.5);
}

// The uniform drift term -(H^2 omega^2/16)/sinh^2(kd) t makes the wavelength-mean of the
// dynamic residual vanish beyond second order; without it the mean would be exactly -C.
TEST(FreeSurface, Stokes2DriftCancelsMeanDynamicResidual) {
  const double k = 1.5 / kDepth, om = 2 * kPi / kT;
  hw::Stokes2Wave w(kH, kT, kDepth, kG, 0.0);
  const double C = -(kH * kH * om * om / 16) / std::pow(std::sinh(1.5), 2);
  EXPECT_NEAR(w.drift_rate(), C, 1e-14 * std::abs(C));
  EXPECT_NEAR(w.potential(1.0, -2.0, 3.0 + kT) - w.potential(1.0, -2.0, 3.0), C * kT, 1e-9 * std::abs(C * kT));
  const auto r = surface_residuals(w, k, om, one_wavelength(w.wavelength(), 64));
  EXPECT_LT(std::abs(r.dynamic_mean), 1e-3 * std::abs(C) / (kG / k)) << r.dynamic_mean;
}

TEST(FreeSurface, StreamFunctionDriftCancelsMeanDynamicResidual) {
  hw::StreamFunctionWave w(0.06 * kL, kT, kDepth, kG, 0.0);
  const double c = w.phase_speed();
  EXPECT_NEAR(w.drift_rate(), c * c / 2 + kG * kDepth - w.bernoulli_constant(), 1e-12 * kG * kDepth);
  EXPECT_LT(w.drift_rate(), 0.0);  // same sign as the Stokes value
  const auto r = surface_residuals(w, w.wavenumber(), 2 * kPi / kT, one_wavelength(w.wavelength(), 32));
  EXPECT_LT(std::abs(r.dynamic_mean), 1e-10);
}

TEST(FreeSurface, JonswapResidualIsSecondOrderInSteepness) {
  const double tp = kT, kp = 1.5 / kDepth, om = 2 * kPi / tp;
  const auto pts = samples(kL, tp, 12);
  const auto a = surface_residuals(*hw::make_wave_theory(jonswap(kH / 2, tp), kDepth, kG), kp, om, pts);
  const auto b = surface_residuals(*hw::make_wave_theory(jonswap(kH / 4, tp), kDepth, kG), kp, om, pts);
  EXPECT_NEAR(a.kinematic / b.kinematic, 4.0, 0.8);
  EXPECT_NEAR(a.dynamic / b.dynamic, 4.0, 0.8);
  EXPECT_LE(a.dynamic, std::pow(kp * kH / 2, 2) * 2);
}

// ---------------------------------------------------------------------------------------------
TEST(Stokes2, SecondOrderVelocityAddsUnderCrest) {
  hw::LinearWave lin(kH, kT, kDepth, kG, 1.0);
  hw::Stokes2Wave s2(kH, kT, kDepth, kG, 1.0);
  for (double z : {-kDepth, -5.0, -1.0, 0.0}) {
    EXPECT_GT(s2.velocity(1.0, z, 0.0).u, lin.velocity(1.0, z, 0.0).u) << z;  // crest
    EXPECT_GT(s2.velocity(1.0 + kL / 2, z, 0.0).u, lin.velocity(1.0 + kL / 2, z, 0.0).u) << z;  // trough
  }
  EXPECT_GT(s2.eta(1.0, 0.0), kH / 2);
  EXPECT_GT(s2.eta(1.0 + kL / 2, 0.0), -kH / 2);
}

// ---------------------------------------------------------------------------------------------
TEST(StreamFunction, LowWaveReproducesStokes2) {
  const double H = 0.005 * kL;
  hw::StreamFunctionWave sf(H, kT, kDepth, kG, 0.0);
  hw::Stokes2Wave s2(H, kT, kDepth, kG, 0.0);
  hw::LinearWave lin(H, kT, kDepth, kG, 0.0);
  double d_s2 = 0.0, d_lin = 0.0;
  for (int i = 0; i < 64; ++i) {  // same phase theta (the wavenumbers differ at O(H^2))
    const double th = 2 * kPi * i / 64;
    const double e = sf.eta(th / sf.wavenumber(), 0.0);
    d_s2 = std::max(d_s2, std::abs(e - s2.eta(th / s2.wavenumber(), 0.0)));
    d_lin = std::max(d_lin, std::abs(e - lin.eta(th / lin.wavenumber(), 0.0)));
  }
  EXPECT_LE(d_s2, 3e-4 * H);
  EXPECT_GT(d_lin, 10 * d_s2);  // the second harmonic is resolved
  EXPECT_NEAR(sf.wavelength(), s2.wavelength(), 1e-3 * s2.wavelength());
}

struct SteepWave {
  double d = 10.0, k = 0.1;  // k d = 1
  double T = period_for_kd(1.0, 10.0);
  double H = 0.5 * hw::breaking_height(T, 10.0, kG);
};

TEST(StreamFunction, SteepWavePhaseSpeedMatchesStokesThirdOrder) {
  const SteepWave s;
  hw::StreamFunctionWave w(s.H, s.T, s.d, kG, 0.0, 20);
  EXPECT_LE(w.newton_residual(), 1e-10);
  // Stokes' first definition (Fenton 1985): c sqrt(k/g) = C0 + eps^2 C2, eps = k H / 2,
  // C0 = sqrt(tanh kd), C2 = C0 (2 + 7 S^2) / (4 (1 - S)^2), S = sech(2 kd), at the solution's k.
  const double k = w.wavenumber(), kd = k * s.d, eps = k * s.H / 2;
  const double S = 1 / std::cosh(2 * kd), C0 = std::sqrt(std::tanh(kd));
  const double c3 = std::sqrt(kG / k) * (C0 + eps * eps * C0 * (2 + 7 * S * S) / (4 * (1 - S) * (1 - S)));
  const double c1 = std::sqrt(kG / k) * C0;
  EXPECT_NEAR(w.phase_speed(), c3, 0.005 * c3);
  EXPECT_LT(std::abs(w.phase_speed() - c3), 0.1 * (c3 - c1));  // captures the nonlinear speed-up
  EXPECT_NEAR(w.phase_speed() * w.period(), w.wavelength(), 1e-12 * w.wavelength());
  // Nonlinear wave is longer than the linear one of the same period (c_E = 0).
  EXPECT_GT(w.wavelength(), 2 * kPi / s.k * 1.01);
  // Crest higher above still water than the trough is below it.
  const double crest = w.eta(0.0, 0.0), trough = w.eta(w.wavelength() / 2, 0.0);
  EXPECT_NEAR(crest - trough, s.H, 1e-9 * s.H);
  EXPECT_GT(crest, -trough * 1.3);
  EXPECT_GT(crest, 0.55 * s.H);
}

TEST(StreamFunction, Order20And32Agree) {
  const SteepWave s;
  hw::StreamFunctionWave a(s.H, s.T, s.d, kG, 0.0, 20), b(s.H, s.T, s.d, kG, 0.0, 32);
  EXPECT_LE(b.newton_residual(), 1e-10);
  double worst = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double x = a.wavelength() * i / 50.0, t = 0.37 * s.T;
    worst = std::max(worst, std::abs(a.eta(x, t) - b.eta(x, t)));
  }
  EXPECT_LE(worst, 1e-6 * s.H);
}

// Fenton's Fourier program, as published with a case of the Proteus wave tank
// (erdc/proteus nonlinearWaves: H = 0.15 m, T = 2 s, d = 0.4 m, g = 9.81, Eulerian current 0,
// 8 terms): L/d = 9.7556, c/sqrt(gd) = 0.9850, Q/(d sqrt(gd)) = 0.9684, R/(gd) = 1.4901 and
// the coefficients B_j sqrt(k^3/g) below (8 digits printed). The same formulation at N = 8
// must reproduce them to the printed digits; N = 20 is the converged wave.
TEST(StreamFunction, MatchesFentonsPublishedSolution) {
  const double d = 0.4, v = std::sqrt(kG * d);
  const double fenton_b[8] = {1.3540388e-01, 2.4808040e-02, 4.2638109e-03, 5.5394551e-04,
                              2.8092385e-05, -9.2614498e-06, -2.9120354e-06, -2.9538392e-07};
  hw::StreamFunctionWave w8(0.15, 2.0, d, kG, 0.0, 8);
  const double k = w8.wavenumber();
  for (int j = 0; j < 8; ++j)
    EXPECT_NEAR(w8.coefficients()[j] * k * std::sqrt(k / kG), fenton_b[j], 1e-9) << j + 1;
  hw::StreamFunctionWave w(0.15, 2.0, d, kG, 0.0, 20);
  EXPECT_NEAR(w.wavelength() / d, 9.7556, 6e-5);
  EXPECT_NEAR(w.phase_speed() / v, 0.9850, 6e-5);
  EXPECT_NEAR(w.volume_flux() / (d * v), 0.9684, 6e-5);
  EXPECT_NEAR(w.bernoulli_constant() / (kG * d), 1.4901, 6e-5);
  EXPECT_NEAR(w.eulerian_current(), 0.0, 1e-14);
  EXPECT_LE(w.newton_residual(), 1e-10);
}

TEST(StreamFunction, EulerianCurrentShiftsPhaseSpeed) {
  const double cE = 0.5;
  hw::StreamFunctionWave w(kH, kT, kDepth, kG, 0.0, 20, cE);
  EXPECT_NEAR(w.eulerian_current(), cE, 1e-12);
  EXPECT_NEAR(w.phase_speed() - w.mean_fluid_speed(), cE, 1e-12);
  // Time-mean horizontal velocity at a fixed point below the trough is the Eulerian current.
  double mean_u = 0.0;
  for (int i = 0; i < 64; ++i) mean_u += w.velocity(0.0, -5.0, kT * i / 64).u / 64;
  EXPECT_NEAR(mean_u, cE, 1e-10);
  EXPECT_LE(w.newton_residual(), 1e-10);
}

// ---------------------------------------------------------------------------------------------
TEST(Jonswap, DiscreteSpectrumHasExactHs) {
  for (int n : {200, 256, 1000}) {
    const auto p = hw::make_wave_theory(jonswap(2.5, 9.0, 3, n), 30.0, kG);
    const auto& w = dynamic_cast<const hw::JonswapWave&>(*p);
    ASSERT_EQ(static_cast<int>(w.components().size()), n);
    double m0 = 0.0;
    for (const auto& c : w.components()) m0 += 0.5 * c.amplitude * c.amplitude;
    EXPECT_NEAR(4 * std::sqrt(m0), 2.5, 1e-10 * 2.5) << n;
    EXPECT_EQ(w.period(), 9.0);
    EXPECT_EQ(w.height(), 2.5);
    EXPECT_NEAR(w.wavelength(), 2 * kPi / hw::wavenumber(2 * kPi / 9.0, 30.0, kG), 1e-12);
  }
}

TEST(Jonswap, PeakAtComponentNearestPeakFrequency) {
  // 200 components put f_p exactly midway between two bins (either may then be the largest:
  // the spectrum falls faster below f_p than above); the others have a clear nearest bin.
  for (int n : {200, 256, 258, 1001}) {
    const auto p = hw::make_wave_theory(jonswap(2.5, 9.0, 3, n), 30.0, kG);
    const auto& c = dynamic_cast<const hw::JonswapWave&>(*p).components();
    const double fp = 1 / 9.0, df = c[1].frequency - c[0].frequency;
    std::size_t imax = 0, inear = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i].amplitude > c[imax].amplitude) imax = i;
      if (std::abs(c[i].frequency - fp) < std::abs(c[inear].frequency - fp)) inear = i;
    }
    const double offset = std::abs(c[inear].frequency - fp) / df;  // in [0, 1/2]
    if (offset < 0.4) {
      EXPECT_EQ(imax, inear) << n;
    } else {
      EXPECT_LE(std::abs(c[imax].frequency - fp), 0.5 * df + 1e-12) << n;
    }
    // Band, spacing and dispersion of the components.
    EXPECT_NEAR(c.front().frequency - 0.5 / 9.0, (c[1].frequency - c[0].frequency) / 2, 1e-15);
    EXPECT_NEAR(c.back().frequency + (c[1].frequency - c[0].frequency) / 2, 3.0 / 9.0, 1e-14);
    for (const auto& ci : c) {
      EXPECT_NEAR(ci.omega * ci.omega, kG * ci.k * std::tanh(ci.k * 30.0), 1e-12 * ci.omega * ci.omega);
      EXPECT_GE(ci.phase, 0.0);
      EXPECT_LT(ci.phase, 2 * kPi);
    }
  }
}

TEST(Jonswap, SeedDeterminesTheSea) {
  const auto a = hw::make_wave_theory(jonswap(2.5, 9.0, 42), 30.0, kG);
  const auto b = hw::make_wave_theory(jonswap(2.5, 9.0, 42), 30.0, kG);
  const auto c = hw::make_wave_theory(jonswap(2.5, 9.0, 43), 30.0, kG);
  double diff = 0.0;
  for (int i = 0; i < 40; ++i) {
    const double x = 7.3 * i, t = 1.9 * i;
    EXPECT_EQ(a->eta(x, t), b->eta(x, t));
    diff = std::max(diff, std::abs(a->eta(x, t) - c->eta(x, t)));
  }
  EXPECT_GT(diff, 0.5);  // Hs = 2.5 m: independent seas differ by metres
}

TEST(Jonswap, FieldsAboveStillWaterAreLinearlyExtrapolated) {
  const auto p = hw::make_wave_theory(jonswap(2.5, 9.0, 5), 30.0, kG);
  const hw::WaveTheory& w = *p;
  const double x = 12.0, t = 3.0, h = 1e-3;
  const hw::Velocity v0 = w.velocity(x, 0.0, t);
  // Slope at z = 0 from below (one-sided, 2nd order).
  const hw::Velocity m1 = w.velocity(x, -h, t), m2 = w.velocity(x, -2 * h, t);
  const double uz = (3 * v0.u - 4 * m1.u + m2.u) / (2 * h), wz = (3 * v0.w - 4 * m1.w + m2.w) / (2 * h);
  const double pz = (3 * w.potential(x, 0.0, t) - 4 * w.potential(x, -h, t) + w.potential(x, -2 * h, t)) / (2 * h);
  for (double z : {0.5, 2.0, 5.0}) {
    const hw::Velocity v = w.velocity(x, z, t);
    EXPECT_NEAR(v.u, v0.u + z * uz, 1e-4 * (1 + z)) << z;
    EXPECT_NEAR(v.w, v0.w + z * wz, 1e-4 * (1 + z)) << z;
    EXPECT_NEAR(w.potential(x, z, t), w.potential(x, 0.0, t) + z * pz, 1e-4 * (1 + z)) << z;
  }
}

// ---------------------------------------------------------------------------------------------
TEST(PhaseConvention, CrestAtXrefAtTimeZeroAndTravelsInPlusX) {
  const double x_ref = 3.7;
  for (const std::string type : {"linear", "stokes2", "stream_function"}) {
    const auto w = hw::make_wave_theory(regular(type, kH, kT, x_ref), kDepth, kG);
    const double crest = w->eta(x_ref, 0.0), L = w->wavelength();
    EXPECT_GT(crest, 0.45 * kH) << type;
    for (int i = 1; i < 40; ++i) EXPECT_GT(crest, w->eta(x_ref + L * i / 40, 0.0)) << type;
    EXPECT_NEAR(d1([&](double x) { return w->eta(x, 0.0); }, x_ref, 1e-3 * L), 0.0, 1e-9 * kH / L) << type;
    // A quarter period later the crest is a quarter wavelength further on.
    EXPECT_NEAR(w->eta(x_ref + L / 4, kT / 4), crest, 1e-9 * kH) << type;
    EXPECT_EQ(w->name(), type);
    EXPECT_EQ(w->period(), kT);
    EXPECT_EQ(w->height(), kH);
    EXPECT_EQ(w->depth(), kDepth);
  }
}

// ---------------------------------------------------------------------------------------------
TEST(Factory, RejectsImpossibleWaves) {
  const double T = period_for_kd(1.0, 10.0), hb = hw::breaking_height(T, 10.0, kG);
  EXPECT_NEAR(hb / 10.0, 0.6306, 1e-3);  // Fenton (1990) fit at L/d = 2 pi
  for (const std::string type : {"stream_function", "stokes2", "linear"}) {
    try {
      hw::make_wave_theory(regular(type, 1.01 * hb, T), 10.0, kG);
      ADD_FAILURE() << type << ": no error for H > H_break";
    } catch (const hywave::ParameterError& e) {
      ASSERT_EQ(e.problems().size(), 1u);
      EXPECT_EQ(e.problems()[0].parameter, "height");
      EXPECT_NE(e.problems()[0].message.find("lower the height"), std::string::npos);
    }
  }
  EXPECT_THROW(hw::make_wave_theory(regular("linear", -1.0, 5.0), 10.0, kG), hywave::ParameterError);
  try {
    hw::make_wave_theory(regular("linear", -1.0, 5.0), -10.0, kG);
    ADD_FAILURE() << "no error for a negative height and depth";
  } catch (const hywave::ParameterError& e) {  // every problem, named as in WaveParams
    ASSERT_EQ(e.problems().size(), 2u);
    EXPECT_EQ(e.problems()[0].parameter, "depth");
    EXPECT_EQ(e.problems()[1].parameter, "height");
  }
  auto bad = regular("stream_function", 1.0, 5.0);
  bad.order = 0;
  EXPECT_THROW(hw::make_wave_theory(bad, 10.0, kG), hywave::ParameterError);
  EXPECT_THROW(hw::make_wave_theory(jonswap(2.0, 0.0), 10.0, kG), hywave::ParameterError);
  auto band = jonswap(2.0, 8.0);
  band.f_min_factor = 2.0;
  EXPECT_THROW(hw::make_wave_theory(band, 10.0, kG), hywave::ParameterError);
}

TEST(Factory, BreakingHeightLimits) {
  // Deep water: H_max -> 0.141 L; shallow water: H_max -> 0.833 d.
  const double T = 4.0, L = kG * T * T / (2 * kPi);
  EXPECT_NEAR(hw::breaking_height(T, 500.0, kG) / L, 0.141063, 1e-3);
  EXPECT_NEAR(hw::breaking_height(5000.0, 1.0, kG), 0.8332, 1e-3);
}

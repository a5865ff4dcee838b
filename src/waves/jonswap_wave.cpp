// JONSWAP spectrum (Hasselmann et al. 1973), f_p = 1 / Tp:
//   S(f) = alpha g^2 (2 pi)^-4 f^-5 exp(-5/4 (f_p/f)^4) gamma^r,
//   r = exp(-(f - f_p)^2 / (2 sigma^2 f_p^2)),  sigma = 0.07 (f <= f_p), 0.09 (f > f_p).
// Discretisation: N equal bins of width df = (f_max - f_min)/N, components at the bin
// centres f_n = f_min + (n + 1/2) df, amplitudes a_n = sqrt(2 S(f_n) df). alpha is not the
// Phillips constant but is set so that the DISCRETE m0 = sum_n S(f_n) df = Hs^2/16, i.e.
// 4 sqrt(sum a_n^2 / 2) = Hs exactly. Phases epsilon_n = 2 pi u_n with
// u_n = (rng() >> 11) 2^-53 from std::mt19937_64(seed), n = 0..N-1 in frequency order
// (std::mt19937_64 is fully specified by the standard, so a seed gives the same sea on every
// platform; std::uniform_real_distribution is not specified and is avoided).
//
// Each component is a linear (Airy) wave with k_n from omega^2 = g k tanh(kd); see
// linear_wave.cpp. Above still water (z > 0) the cosh/sinh profiles of short components would
// grow exponentially into the crests; instead the fields are extended linearly from z = 0
// ("linear extrapolation" stretching):
//   phi(z) = phi(0) + z phi_z(0),  u(z) = u(0) + z u_z(0),  w(z) = w(0) + z w_z(0).
// Consequently above z = 0, u = dphi/dx still holds exactly, but w differs from dphi/dz by
// z w_z(0) (O(k z) relatively) and Laplace's equation holds only to O(z): the extension is a
// modelling choice for kinematics in crests, not an exact potential flow.
// The uniform drift of the potential is the sum of the per-component second-order terms of
// linear_wave.cpp, sum_n -(a_n^2 omega_n^2/4)/sinh^2(k_n d); cross terms between components
// oscillate at difference frequencies and are not uniform, so they are left out.
#include "waves/jonswap_wave.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "waves/depth_profile.hpp"

namespace hywave::waves {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// JONSWAP shape without the scale alpha g^2 (2 pi)^-4.
double jonswap_shape(double f, double fp, double gamma) {
  const double sigma = f <= fp ? 0.07 : 0.09;
  const double r = std::exp(-(f - fp) * (f - fp) / (2.0 * sigma * sigma * fp * fp));
  const double q = fp / f;
  return std::pow(f, -5.0) * std::exp(-1.25 * q * q * q * q) * std::pow(gamma, r);
}
}  // namespace

JonswapWave::JonswapWave(const JonswapParams& p, double depth, double g)
    : hs_(p.hs), tp_(p.tp), depth_(depth), g_(g), x_ref_(p.x_ref) {
  const int n = p.components;
  const double fp = 1.0 / p.tp;
  const double f0 = p.f_min_factor * fp, f1 = p.f_max_factor * fp;
  df_ = (f1 - f0) / n;
  comp_.resize(n);
  double m0 = 0.0;
  for (int i = 0; i < n; ++i) {
    comp_[i].frequency = f0 + (i + 0.5) * df_;
    comp_[i].amplitude = jonswap_shape(comp_[i].frequency, fp, p.gamma);  // S, unscaled
    m0 += comp_[i].amplitude * df_;
  }
  const double scale = p.hs * p.hs / 16.0 / m0;
  std::mt19937_64 rng(p.seed);
  tanh_kd_.resize(n);
  for (int i = 0; i < n; ++i) {
    WaveComponent& c = comp_[i];
    c.amplitude = std::sqrt(2.0 * scale * c.amplitude * df_);
    c.omega = kTwoPi * c.frequency;
    c.k = waves::wavenumber(c.omega, depth, g);
    c.phase = kTwoPi * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
    tanh_kd_[i] = std::tanh(c.k * depth);
    const double s = std::sinh(c.k * depth);
    drift_rate_ -= 0.25 * c.amplitude * c.amplitude * c.omega * c.omega / (s * s);
  }
  wavelength_ = kTwoPi / waves::wavenumber(kTwoPi / p.tp, depth, g);
}

double JonswapWave::eta(double x, double t) const {
  double e = 0.0;
  for (const WaveComponent& c : comp_) e += c.amplitude * std::cos(c.k * (x - x_ref_) - c.omega * t + c.phase);
  return e;
}

Velocity JonswapWave::velocity(double x, double z, double t) const {
  const double zb = std::min(z, 0.0), dz = z - zb;  // dz > 0 only above still water
  Velocity v;
  for (std::size_t i = 0; i < comp_.size(); ++i) {
    const WaveComponent& c = comp_[i];
    const double th = c.k * (x - x_ref_) - c.omega * t + c.phase;
    const double a = g_ * c.amplitude * c.k / c.omega;
    const DepthProfile pr = depth_profile(c.k, zb, depth_);
    // At z = 0: u_z = a k tanh(kd) cos, w_z = a k sin (cosh ratio 1, sinh ratio tanh).
    v.u += a * (pr.cosh_ratio + dz * c.k * tanh_kd_[i]) * std::cos(th);
    v.w += a * (pr.sinh_ratio + dz * c.k) * std::sin(th);
  }
  return v;
}

double JonswapWave::potential(double x, double z, double t) const {
  const double zb = std::min(z, 0.0), dz = z - zb;
  double phi = 0.0;
  for (std::size_t i = 0; i < comp_.size(); ++i) {
    const WaveComponent& c = comp_[i];
    const double th = c.k * (x - x_ref_) - c.omega * t + c.phase;
    const DepthProfile pr = depth_profile(c.k, zb, depth_);
    phi += g_ * c.amplitude / c.omega * (pr.cosh_ratio + dz * c.k * tanh_kd_[i]) * std::sin(th);
  }
  return phi + drift_rate_ * t;
}

}  // namespace hywave::waves

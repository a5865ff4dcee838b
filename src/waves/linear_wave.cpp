// Linear (Airy) wave, u = +grad phi, theta = k (x - x_ref) - omega t:
//   eta = H/2 cos(theta)
//   phi = g H / (2 omega) cosh(k (z + d)) / cosh(k d) sin(theta) + C t
//   u   = g H k / (2 omega) cosh(k (z + d)) / cosh(k d) cos(theta)
//   w   = g H k / (2 omega) sinh(k (z + d)) / cosh(k d) sin(theta)
// (e.g. Dean & Dalrymple 1991, ch. 4, with their u = -grad phi turned into ours).
// The fields are evaluated at any z (also above still water, up to the crest).
//
// Uniform Bernoulli drift C: with zero Bernoulli constant the surface condition
//   phi_t + g eta + |grad phi|^2 / 2 = 0  at z = eta
// has, at second order in H and averaged over a period, expanding about z = 0,
//   C + <eta phi_tz(0)> + <u^2 + w^2>(0) / 2 = 0.
// With the first-order fields, <eta phi_tz> = -g k tanh(kd) H^2 / 8 = -H^2 omega^2 / 8 and
// <u^2 + w^2>/2 = (H omega / 2)^2 (coth^2(kd) + 1) / 4, so
//   C = H^2 omega^2 / 16 (1 - coth^2(kd)) = -(H^2 omega^2 / 16) / sinh^2(kd).
// It is the same term as in second-order Stokes theory (the second harmonic has no mean);
// it only shifts phi uniformly (no velocity) but keeps the mean of phi(x, eta, t) evolving
// as the nonlinear free-surface condition requires, so a fully nonlinear model fed by this
// theory does not see a growing mismatch in phi.
#include "waves/linear_wave.hpp"

#include <cmath>
#include <numbers>

#include "waves/depth_profile.hpp"

namespace hywave::waves {

LinearWave::LinearWave(double height, double period, double depth, double g, double x_ref)
    : height_(height), period_(period), depth_(depth), g_(g), x_ref_(x_ref) {
  omega_ = 2.0 * std::numbers::pi / period;
  k_ = waves::wavenumber(omega_, depth, g);
  const double s = std::sinh(k_ * depth);
  drift_rate_ = -(height * height * omega_ * omega_ / 16.0) / (s * s);
}

double LinearWave::wavelength() const { return 2.0 * std::numbers::pi / k_; }

double LinearWave::eta(double x, double t) const { return 0.5 * height_ * std::cos(phase(x, t)); }

Velocity LinearWave::velocity(double x, double z, double t) const {
  const double th = phase(x, t);
  const DepthProfile p = depth_profile(k_, z, depth_);
  const double a = g_ * height_ * k_ / (2.0 * omega_);
  return {a * p.cosh_ratio * std::cos(th), a * p.sinh_ratio * std::sin(th)};
}

double LinearWave::potential(double x, double z, double t) const {
  const DepthProfile p = depth_profile(k_, z, depth_);
  return g_ * height_ / (2.0 * omega_) * p.cosh_ratio * std::sin(phase(x, t)) + drift_rate_ * t;
}

}  // namespace hywave::waves

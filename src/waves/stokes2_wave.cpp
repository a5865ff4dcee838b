// Second-order Stokes wave (Dean & Dalrymple 1991, eqs. 11.23-11.27), theta = k (x - x_ref) - omega t,
// linear dispersion unchanged at this order:
//   eta = H/2 cos(theta) + (H^2 k / 16) cosh(kd) (2 + cosh 2kd) / sinh^3(kd) cos(2 theta)
//   phi = phi_linear + (3/32) H^2 omega cosh(2k(z + d)) / sinh^4(kd) sin(2 theta) + C t.
// Dean & Dalrymple use u = -grad phi, phi = -(g H / 2 omega) ... ; in our u = +grad phi both
// harmonics change sign together, so the second-order term enters with a PLUS sign and
//   u2 = (3/16) H^2 omega k cosh(2k(z + d)) / sinh^4(kd) cos(2 theta),
// positive under the crest (theta = 0), which steepens the crest velocity as it must.
// C = -(H^2 omega^2/16) / sinh^2(kd) is the uniform Bernoulli drift derived in linear_wave.cpp
// (the mean, second-order part of the free-surface dynamic condition with zero Bernoulli
// constant; the second harmonic itself has zero mean, so it does not contribute). The test
// DynamicConditionMeanIsThirdOrder checks it: without C the period-mean residual is O(H^2).
//
// Hyperbolic factors are rewritten for large kd:
//   cosh(kd)(2 + cosh 2kd)/sinh^3(kd) = (2 + sech^2 kd) / tanh^3 kd   (-> 2: deep water ka^2/2),
//   cosh(2kd) / sinh^4(kd) = 1/sinh^4 + 2/sinh^2                       (-> 0).
#include "waves/stokes2_wave.hpp"

#include <cmath>

#include "waves/depth_profile.hpp"

namespace hywave::waves {

Stokes2Wave::Stokes2Wave(double height, double period, double depth, double g, double x_ref)
    : first_(height, period, depth, g, x_ref), x_ref_(x_ref) {
  const double k = first_.wavenumber(), kd = k * depth, H = height;
  const double th = std::tanh(kd), ch = std::cosh(kd);
  const double sech2 = 1.0 / (ch * ch);
  eta2_ = H * H * k / 16.0 * (2.0 + sech2) / (th * th * th);
  const double s = std::sinh(kd);
  const double is2 = 1.0 / (s * s);
  phi2_ = 3.0 / 32.0 * H * H * first_.omega() * (is2 * is2 + 2.0 * is2);
}

double Stokes2Wave::eta(double x, double t) const {
  const double th = first_.wavenumber() * (x - x_ref_) - first_.omega() * t;
  return first_.eta(x, t) + eta2_ * std::cos(2.0 * th);
}

Velocity Stokes2Wave::velocity(double x, double z, double t) const {
  const double k = first_.wavenumber();
  const double th = k * (x - x_ref_) - first_.omega() * t;
  const DepthProfile p = depth_profile(2.0 * k, z, first_.depth());  // ratios to cosh(2kd)
  Velocity v = first_.velocity(x, z, t);
  v.u += 2.0 * k * phi2_ * p.cosh_ratio * std::cos(2.0 * th);
  v.w += 2.0 * k * phi2_ * p.sinh_ratio * std::sin(2.0 * th);
  return v;
}

double Stokes2Wave::potential(double x, double z, double t) const {
  const double k = first_.wavenumber();
  const double th = k * (x - x_ref_) - first_.omega() * t;
  const DepthProfile p = depth_profile(2.0 * k, z, first_.depth());
  return first_.potential(x, z, t) + phi2_ * p.cosh_ratio * std::sin(2.0 * th);
}

}  // namespace hywave::waves

#pragma once
// Depth-attenuation ratios of linear wave fields,
//   cosh(k (z + d)) / cosh(k d)   and   sinh(k (z + d)) / cosh(k d),
// written with decaying exponentials only,
//   (e^{k z} +- e^{-k (z + 2 d)}) / (1 + e^{-2 k d}),
// so that they neither overflow nor lose accuracy in deep water (k d of hundreds),
// where the textbook form would be inf/inf.
#include <cmath>

namespace hywave::waves {

struct DepthProfile {
  double cosh_ratio;  // cosh(k (z + d)) / cosh(k d)
  double sinh_ratio;  // sinh(k (z + d)) / cosh(k d)
};

inline DepthProfile depth_profile(double k, double z, double d) {
  const double a = std::exp(k * z);
  const double b = std::exp(-k * (z + 2.0 * d));
  const double inv = 1.0 / (1.0 + std::exp(-2.0 * k * d));
  return {(a + b) * inv, (a - b) * inv};
}

}  // namespace hywave::waves

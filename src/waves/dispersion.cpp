// Linear dispersion relation of gravity waves on finite depth,
//   omega^2 = g k tanh(k d),
// solved for k by Newton's method in the dimensionless unknown x = k d:
//   F(x) = x tanh(x) - y = 0,  y = omega^2 d / g,  F'(x) = tanh(x) + x sech^2(x).
// F is convex and increasing for x > 0, so Newton converges monotonically from any
// guess; the explicit approximation of Fenton & McKee (1990, Coastal Eng. 14:499),
//   x0 = y / tanh(y^(3/4))^(2/3)   (relative error < 1.7 % for all depths),
// makes it take 2-4 steps to round-off.
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::waves {

double wavenumber(double omega, double depth, double g) {
  if (!(std::isfinite(omega) && omega > 0.0) || !(std::isfinite(depth) && depth > 0.0) ||
      !(std::isfinite(g) && g > 0.0)) {
    throw ParameterError("omega", "linear dispersion needs a positive finite angular frequency, "
                              "water depth and gravity (got omega = " + std::to_string(omega) +
                                  " rad/s, depth = " + std::to_string(depth) +
                                  " m, g = " + std::to_string(g) + " m/s^2)");
  }
  const double y = omega * omega * depth / g;
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int it = 0; it < 50; ++it) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double fp = t + x * (1.0 - t * t);
    const double dx = f / fp;
    x -= dx;
    if (std::abs(dx) <= 4.0 * std::numeric_limits<double>::epsilon() * x) break;
  }
  return x / depth;
}

}  // namespace hywave::waves

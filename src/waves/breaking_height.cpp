// Height of the highest steady wave, H_max/d as a rational function of lambda = L/d:
//   H_max/d = (0.141063 lambda + 0.0095721 lambda^2 + 0.0077829 lambda^3)
//           / (1 + 0.0788340 lambda + 0.0317567 lambda^2 + 0.0093407 lambda^3)
// Fenton (1990), "Nonlinear wave theories", in The Sea vol. 9A, eq. (32): a fit of the
// computed highest waves of Williams (1981, 1985). Limits: H/L -> 0.141 in deep water
// (lambda -> 0), H/d -> 0.833 for long waves (lambda -> inf).
// In Fenton's fit L is the wavelength of the highest wave itself. Here only the period is
// known before solving, so L is the LINEAR wavelength of the period: the highest wave is
// longer than that (about 20 % in deep water), so this limit errs on the safe side (it is
// lower than the true highest wave by up to that factor in deep water, and exact in the
// shallow-water limit).
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::waves {

double breaking_height(double period, double depth, double g) {
  if (!(std::isfinite(period) && period > 0.0)) {
    throw ParameterError("period", "wave period must be positive (got " +
                                         std::to_string(period) + " s)");
  }
  const double k = wavenumber(2.0 * std::numbers::pi / period, depth, g);
  const double lambda = 2.0 * std::numbers::pi / (k * depth);
  const double num = lambda * (0.141063 + lambda * (0.0095721 + lambda * 0.0077829));
  const double den = 1.0 + lambda * (0.0788340 + lambda * (0.0317567 + lambda * 0.0093407));
  return depth * num / den;
}

}  // namespace hywave::waves

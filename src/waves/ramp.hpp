#pragma once
// The start-up ramp of generated waves: r(t) = (1 - cos(pi t / T_ramp)) / 2 for
// 0 <= t < T_ramp, 1 after (0 before); T_ramp <= 0: no ramp. Smooth (C1) at both ends.
#include <cmath>

namespace hywave::waves {

inline double ramp(double t, double t_ramp) {
  if (t_ramp <= 0.0 || t >= t_ramp) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(M_PI * t / t_ramp));
}

}  // namespace hywave::waves

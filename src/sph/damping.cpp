#include "sph/damping.hpp"

#include <algorithm>
#include <cmath>

namespace hywave::sph {

void DampingZone::apply(Particles& P, double dt) const {
  const double width = x_max - x_min;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid || P.x[i] < x_min || P.x[i] > x_max) continue;
    const double chi = std::clamp(interior_at_max ? (x_max - P.x[i]) / width : (P.x[i] - x_min) / width, 0.0, 1.0);
    const double f = std::exp(-strength * chi * chi * dt);
    P.u[i] *= f;
    P.w[i] *= f;
  }
}

}  // namespace hywave::sph

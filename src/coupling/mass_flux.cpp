// Mass flux through the outer open boundary (paper §4.2.1, P14-P19; Chiron et al. 2018,
// Tafuni et al. 2018). The boundary line x = x_outer is cut into segments of height dx from
// the bed up; segment k spans [z_b + k dx, z_b + (k+1) dx] and is wet up to eta^F.
#include <algorithm>
#include <cmath>
#include <limits>

#include "coupling/open_boundary.hpp"

namespace hywave::coupling {

using sph::Kind;

// (P16)-(P19): the mass m of a particle removed at height z is shared by the two segments
// whose centres bracket z, linearly in the vertical distance (the nearer gets more:
// w_1 = 1 - r_1/r_s; docs/theory.md on the paper's labelling).
void OpenEnd::give_to_segments(double z, double m) {
  const double s = (z - z_bed_outer_) / s_.dx - 0.5;  // in units of segments from centre 0
  const long last = static_cast<long>(m_s_.size()) - 1;
  const long k1 = std::clamp(static_cast<long>(std::floor(s)), 0L, last);
  const long k2 = std::min(k1 + 1, last);
  const double w2 = k2 == k1 ? 0.0 : std::clamp(s - k1, 0.0, 1.0);
  m_s_[k1] += m * (1.0 - w2);
  m_s_[k2] += m * w2;
}

void OpenEnd::mass_flux(const sph::Particles& P, double t, double dt, Changes& ch,
                        OpenBoundaryLedger& L) {
  const double dx = s_.dx, eta = far_.eta(geo_.x_outer, t);
  for (std::size_t k = 0; k < m_s_.size(); ++k) {
    const double z0 = z_bed_outer_ + k * dx;
    const double wet = std::clamp(eta - z0, 0.0, dx);
    if (wet <= 0.0) {
      m_s_[k] = 0.0;  // a dry segment keeps no budget (it is not a real mass)
      continue;
    }
    const double zc = z0 + 0.5 * wet;  // centre of the wet part
    const waves::Velocity v = far_.velocity(geo_.x_outer, zc, t);
    const double un = geo_.side * v.u;  // normal into the SPH domain
    const double rho_s = rho_at(zc, eta);
    m_s_[k] += rho_s * wet * un * dt;  // (P14)-(P15)
    const double m_ref = rho_s * dx * dx;
    if (m_s_[k] > m_ref) {
      // inject at the segment centre, with the far-field velocity there
      ch.add.push_back({geo_.x_outer, zc, v.u, v.w, rho_s, m_ref, Kind::open});
      m_s_[k] -= m_ref;
      ++L.injected;
    } else if (m_s_[k] < -m_ref) {
      // remove the open particle of this end nearest to the segment centre
      std::size_t best = P.size();
      double d2best = std::numeric_limits<double>::max();
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::open || ch.marked[i] || !claims(P.x[i])) continue;
        const double d2 = (P.x[i] - geo_.x_outer) * (P.x[i] - geo_.x_outer) +
                          (P.z[i] - zc) * (P.z[i] - zc);
        if (d2 < d2best) d2best = d2, best = i;
      }
      if (best < P.size()) {
        m_s_[k] += P.m[best];
        ch.mark(best);
        ++L.removed_segment;
      }
    }
  }
}

}  // namespace hywave::coupling

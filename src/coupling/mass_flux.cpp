// Mass flux through the outer open boundary (paper §4.2.1, P14-P19; Chiron et al. 2018,
// Tafuni et al. 2018). The boundary line x = x_outer is cut into segments of height dx from
// the bed up; segment k spans [z_b + k dx, z_b + (k+1) dx] and is wet up to eta^F.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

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
  if (s_.inflow == OpenBoundarySettings::Inflow::rows)
    row_inflow(P, t, ch, L);
  else
    segment_inflow(P, t, dt, ch, L);
}

void OpenEnd::segment_inflow(const sph::Particles& P, double t, double dt, Changes& ch,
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
        if (d2 < d2best || (d2 == d2best && best < P.size() && P.id[i] < P.id[best])) d2best = d2, best = i;
      }
      if (best < P.size()) {
        m_s_[k] += P.m[best];
        ch.mark(best);
        ++L.removed_segment;
      }
    }
  }
}

// Row by row (coupling.open_inflow: rows). The open particles move with the far field: a
// lattice that keeps its rows dx apart. When an open particle near the boundary is a full
// dx in from it and the place one dx behind it, at its height, is free (no open particle
// within 3/4 dx) and the far field flows in there, a particle joins its row there, with the
// far field's velocity and the hydrostatic density. Particles leave where they cross the outer
// boundary (classify). So the lattice stays whole and its inflow is the far field's. The
// segments' budget (P14-P15) does the same on average, but its injections at the segment
// centres are not in step with the rows: a particle that left through the boundary gave its
// mass to the two segments about its height, and the crest brought it back late or in
// another row. Under a wave the open zone's water near the boundary fell by up to five
// layers within four periods (OpenBoundary.AWaveKeepsTheOpenZoneFull: 17.6 particles missing
// from the first 0.3 m, against 2.2 with rows), and the open particles, moving with the far
// field, carried the gap to the relaxation zone (docs/theory.md).
void OpenEnd::row_inflow(const sph::Particles& P, double t, Changes& ch,
                         OpenBoundaryLedger& L) const {
  const double dx = s_.dx, r2 = 0.5625 * dx * dx;
  std::vector<std::size_t>& near = near_;  // open particles within 3 dx of the boundary,
  near.clear();                           // outermost first
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::open && !ch.marked[i] && claims(P.x[i]) && geo_.xi(P.x[i]) < 3.0 * dx)
      near.push_back(i);
  // (equal distances, a lattice column's: by id, so that the additions do not depend on the
  // particles' order)
  std::sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) {
    const double xa = geo_.xi(P.x[a]), xb = geo_.xi(P.x[b]);
    return xa < xb || (xa == xb && P.id[a] < P.id[b]);
  });
  const std::size_t added_before = ch.add.size();
  for (std::size_t j : near) {
    if (geo_.xi(P.x[j]) < dx) continue;  // no room behind it
    const double xn = P.x[j] - geo_.side * dx, zn = P.z[j];
    bool taken = false;
    for (std::size_t i : near)
      taken |= (P.x[i] - xn) * (P.x[i] - xn) + (P.z[i] - zn) * (P.z[i] - zn) < r2;
    for (std::size_t a = added_before; a < ch.add.size() && !taken; ++a)
      taken |= (ch.add[a].x - xn) * (ch.add[a].x - xn) + (ch.add[a].z - zn) * (ch.add[a].z - zn) < r2;
    if (taken) continue;
    const double eta = far_.eta(xn, t);
    if (zn > eta) continue;  // above the far field's surface
    const waves::Velocity v = far_.velocity(xn, zn, t);
    if (geo_.side * v.u <= 0.0) continue;  // the flow goes out: the place is left empty
    const double rho = rho_at(zn, eta);
    ch.add.push_back({xn, zn, v.u, v.w, rho, rho * dx * dx, Kind::open});
    ++L.injected;
  }
}

}  // namespace hywave::coupling

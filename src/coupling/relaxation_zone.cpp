// Relaxation particles (paper §4.2.2): the blend (P21) of the horizontal velocity with the
// far field, weighted by alpha_r (P20), and the free surface brought to the blended level
// by removing and adding free-surface particles (Fig. 4).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "coupling/open_boundary.hpp"

namespace hywave::coupling {

using sph::Kind;

void OpenEnd::relax(sph::Particles& P, double t, double dt, Changes& ch,
                    OpenBoundaryLedger& L) const {
  const double dx = s_.dx;
  const double e = s_.blend_dt > 0.0 ? dt / s_.blend_dt : 1.0;  // OpenBoundarySettings
  // columns of width dx over the relaxation zone, from its open-side edge
  const double lo = std::min(geo_.x_open, geo_.x_fluid);
  const std::size_t ncol = static_cast<std::size_t>(std::ceil(geo_.relaxation_length() / dx));
  std::vector<std::size_t>& top = top_;
  top.assign(ncol, P.size());
  const std::size_t n = P.size();
  far_.prepare(t);  // then concurrent queries at t are safe
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::relaxation || !claims(P.x[i]) || ch.marked[i]) continue;
    const double a = alpha(P.x[i], e);
    const waves::Velocity v = far_.velocity(P.x[i], P.z[i], t);
    P.u[i] = a * P.u[i] + (1.0 - a) * v.u;                  // (P21) on u_x
    if (s_.relax_w) P.w[i] = a * P.w[i] + (1.0 - a) * v.w;  // and on w (coupling.relax_w)
  }
  if (!s_.surface_particles) return;  // coupling.surface_particles: false
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::relaxation || !claims(P.x[i]) || ch.marked[i]) continue;
    const long c = static_cast<long>(std::floor((P.x[i] - lo) / dx));
    if (c < 0 || c >= static_cast<long>(ncol)) continue;
    std::size_t& tc = top[static_cast<std::size_t>(c)];
    // (equal heights: the lower id, so that the choice does not depend on the particles' order)
    if (tc == P.size() || P.z[i] > P.z[tc] || (P.z[i] == P.z[tc] && P.id[i] < P.id[tc])) tc = i;
  }
  column_tops(P);
  // The free surface (Fig. 4). A column's highest particle is its free-surface particle
  // (a relaxation zone lies where the surface is single-valued; Marrone et al.'s detection
  // finds the same particles there at the cost of a neighbour pass: docs/theory.md). Its
  // surface is dx/2 above its centre (the lattice's top row sits dx/2 below eta). Over
  // several ranks every rank sees every column's top; the rank that holds it acts on it.
  const std::vector<Top>& T = tops_;
  for (std::size_t c = 0; c < ncol; ++c) {
    if (!T[c].any) continue;
    const double eta_s = T[c].z + 0.5 * dx;
    const double a = alpha(T[c].x, e);
    const double eta_t = a * eta_s + (1.0 - a) * far_.eta(T[c].x, t);  // (P21) on eta
    // For an addition the surface is the highest of this and the two neighbouring columns:
    // particles drifting through the fixed columns leave a column without its top-row
    // particle for a while, and judged alone such a column looked a layer low; additions
    // there (never balanced by removals, which need a particle a layer too high) filled
    // the current case's domain by 10 % in 3 s.
    double eta_w = eta_s;
    for (std::size_t cn : {c - 1, c + 1})
      if (cn < ncol && T[cn].any) eta_w = std::max(eta_w, T[cn].z + 0.5 * dx);
    const double eta_tw = a * eta_w + (1.0 - a) * far_.eta(T[c].x, t);
    const std::size_t i = T[c].local;
    if (i == P.size()) continue;  // another rank's
    if (eta_s - eta_t > dx) {
      ch.mark(i);  // stands more than dx above the blended surface
      ++L.surface_removed;
      L.surface_mass_out += P.m[i];
    } else if (eta_tw - eta_w > dx) {
      // more than dx below: a new particle one dx above it, with its state, unless the
      // top particle of a neighbouring column is already within dx/2 of that place
      const double xa = P.x[i], za = P.z[i] + dx;
      bool crowded = false;
      for (std::size_t cn : {c - 1, c + 1}) {
        if (cn >= ncol || !T[cn].any) continue;  // (c - 1 wraps for c = 0)
        crowded |= (T[cn].x - xa) * (T[cn].x - xa) + (T[cn].z - za) * (T[cn].z - za) < 0.25 * dx * dx;
      }
      if (crowded) continue;
      ch.add.push_back({xa, za, P.u[i], P.w[i], P.rho[i], P.m[i], Kind::relaxation});
      ++L.surface_added;
      L.surface_mass_in += P.m[i];
    }
  }
}

// Each column's top particle (top_, this rank's), and over several ranks the highest of
// all ranks' tops, the lower id among equal heights, with its state from its rank
void OpenEnd::column_tops(const sph::Particles& P) const {
  const std::size_t ncol = top_.size(), none = P.size();
  std::vector<Top>& T = tops_;
  T.assign(ncol, Top{});
  for (std::size_t c = 0; c < ncol; ++c) {
    const std::size_t i = top_[c];
    if (i == none) {
      T[c].local = none;
      continue;
    }
    T[c] = {true, P.x[i], P.z[i], P.u[i], P.w[i], P.rho[i], P.m[i], P.id[i], i};
  }
  if (!comm_ || comm_->size() == 1) return;
  const double low = -std::numeric_limits<double>::infinity();
  std::vector<double>& b = column_buf_;
  b.assign(ncol, low);
  for (std::size_t c = 0; c < ncol; ++c)
    if (T[c].any) b[c] = T[c].z;
  comm_->max(b.data(), static_cast<int>(ncol));  // the highest
  std::vector<double> id(ncol, low);
  for (std::size_t c = 0; c < ncol; ++c)
    if (T[c].any && T[c].z == b[c]) id[c] = -static_cast<double>(T[c].id);
  comm_->max(id.data(), static_cast<int>(ncol));  // the lowest id among them
  std::vector<double> st(7 * ncol, 0.0);
  for (std::size_t c = 0; c < ncol; ++c) {
    const bool mine = T[c].any && T[c].z == b[c] && -static_cast<double>(T[c].id) == id[c];
    if (!mine) T[c].local = none;
    if (mine) {
      double* q = &st[7 * c];
      q[0] = 1.0, q[1] = T[c].x, q[2] = T[c].z, q[3] = T[c].u, q[4] = T[c].w, q[5] = T[c].rho, q[6] = T[c].m;
    }
  }
  comm_->sum(st.data(), static_cast<int>(st.size()));
  for (std::size_t c = 0; c < ncol; ++c) {
    const double* q = &st[7 * c];
    const std::size_t local = T[c].local;
    T[c] = {q[0] > 0, q[1], q[2], q[3], q[4], q[5], q[6], static_cast<std::int64_t>(-id[c]), local};
  }
}

}  // namespace hywave::coupling

// The energy budget of the right-hand side (dissipation.hpp): the reference sums of
// rhs_reference.cpp, each term's power kept apart.
#include "sph/dissipation.hpp"
#include "sph/fluid.hpp"

#include <cmath>
#include <vector>

namespace hywave::sph {

namespace {
// the pair's other particle is water (its terms are the fluid's own) or a wall
inline bool water_partner(Kind k) { return k == Kind::fluid || k == Kind::relaxation || k == Kind::halo; }
}  // namespace

TermPowers term_powers(const Particles& P, const Kernel& K, const RhsParams& prm, const CellList& cells,
                       double x_min, double x_max, const double* a_air_x, const double* a_air_z,
                       const std::uint16_t* region) {
  const std::size_t n = P.size();
  const double r2_max = K.support2();
  auto V = [&](std::size_t j) { return P.m[j] / P.rho[j]; };
  // <grad rho>^L at every particle near the window (pass 1 of rhs.hpp)
  std::vector<double> gx(n, 0.0), gz(n, 0.0);
  const double reach = 2.0 * K.support();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.x[i] < x_min - reach || P.x[i] > x_max + reach) continue;
    double bxx = 0, bxz = 0, bzz = 0, sx = 0, sz = 0;
    cells.for_each_near(P.x[i], P.z[i], [&](std::size_t j) {
      if (j == i || (region && !regions_meet(region[i], region[j]))) return;
      const double rx = P.x[j] - P.x[i], rz = P.z[j] - P.z[i], r2 = rx * rx + rz * rz;
      if (!(r2 < r2_max)) return;
      const double f = -K.F(r2) * V(j);  // gradW_ij V_j = f r_ji
      bxx += rx * rx * f, bxz += rx * rz * f, bzz += rz * rz * f;
      sx += (P.rho[j] - P.rho[i]) * f * rx, sz += (P.rho[j] - P.rho[i]) * f * rz;
    });
    const double mean = 0.5 * (bxx + bzz), half = 0.5 * (bxx - bzz);
    const double lambda = mean - std::sqrt(half * half + bxz * bxz);
    if (lambda >= prm.renorm_lambda_min) {
      const double det = bxx * bzz - bxz * bxz;
      gx[i] = (bzz * sx - bxz * sz) / det, gz[i] = (-bxz * sx + bxx * sz) / det;
    } else {
      gx[i] = sx, gz[i] = sz;
    }
  }
  const double delta_hc = prm.delta * prm.h * prm.c0;
  const Fluid fluid{prm.rho0, prm.c0, 0.0};
  double v_w = 0, v_b = 0, d_w = 0, d_b = 0, p_w = 0, p_b = 0, air = 0, v_s = 0, d_s = 0, p_s = 0;
#pragma omp parallel for schedule(static) reduction(+ : v_w, v_b, d_w, d_b, p_w, p_b, air, v_s, d_s, p_s)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P.kind[i]) || P.x[i] < x_min || P.x[i] > x_max) continue;
    const double rho_i = P.rho[i], ui = P.u[i], wi = P.w[i], m = P.m[i];
    if (a_air_x) air += m * (ui * a_air_x[i] + wi * a_air_z[i]);
    const double e_rho = m * fluid.pressure(rho_i) / (rho_i * rho_i);  // m p / rho^2
    cells.for_each_near(P.x[i], P.z[i], [&](std::size_t j) {
      if (j == i || (region && !regions_meet(region[i], region[j]))) return;
      const double rx = P.x[j] - P.x[i], rz = P.z[j] - P.z[i], r2 = rx * rx + rz * rz;
      if (!(r2 < r2_max)) return;
      const double f = -K.F(r2) * V(j);  // gradW_ij V_j = f r_ji (f >= 0)
      const double uxj = P.u[j] - ui, uzj = P.w[j] - wi, ur = uxj * rx + uzj * rz;
      // viscosity: m_i u_i . (-(1/rho_i) q_ij gradW_ij V_j) (rhs.hpp)
      const double visc = -m / rho_i * viscous_pressure(prm, ur, r2, rho_i, P.rho[j]) * f * (ui * rx + wi * rz);
      // delta: delta h c0 Psi_ij.gradW_ij V_j
      const double psi_r = 2.0 * (P.rho[j] - rho_i) - ((gx[i] + gx[j]) * rx + (gz[i] + gz[j]) * rz);
      const double diff = e_rho * delta_hc * psi_r * f;
      // pressure: -(1/rho_i)(p_i + p_j) gradW V_j . u_i m_i, continuity: -rho_i u_ji.gradW V_j
      const double pres = -m / rho_i * (P.p[i] + P.p[j]) * f * (ui * rx + wi * rz) - e_rho * rho_i * ur * f;
      if (water_partner(P.kind[j]))
        v_w += visc, d_w += diff, p_w += pres;
      else if (region && (region[j] & kGhostRegion))
        v_s += visc, d_s += diff, p_s += pres;
      else
        v_b += visc, d_b += diff, p_b += pres;
    });
  }
  return {v_w, v_b, d_w, d_b, p_w, p_b, air, v_s, d_s, p_s};
}

void DissipationBudget::add(const TermPowers& now, double dt) {
  const auto a = now.values(), b = (started_ ? last_ : now).values();
  auto w = work_.values();
  for (int k = 0; k < TermPowers::size; ++k) w[k] += 0.5 * (a[k] + b[k]) * dt;
  work_ = TermPowers::from(w);
  last_ = now;
  started_ = true;
}

void DissipationBudget::serialize(Archive& a) {
  a.section("sph.dissipation_budget");
  auto w = work_.values(), l = last_.values();
  for (auto& v : w) a(v);
  for (auto& v : l) a(v);
  a(started_);
  work_ = TermPowers::from(w);
  last_ = TermPowers::from(l);
}

}  // namespace hywave::sph

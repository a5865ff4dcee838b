// The reference delta-SPH right-hand side: plain, one kernel evaluation per pair and pass,
// the paper's terms written out one by one. See rhs.hpp for the equations.
#include <cmath>

#include "sph/rhs.hpp"

namespace hywave::sph {

void Derivatives::resize(std::size_t n) {
  // no re-zeroing when the size is unchanged: the RHS writes every entry
  for (auto* a : {&drho, &du, &dw, &grad_rho_x, &grad_rho_z, &lambda}) a->resize(n);
}

namespace {

struct Vec2 {
  double x = 0.0, z = 0.0;
};
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.z + b.z}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.z}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.z * b.z; }

}  // namespace

void rhs_reference(const Particles& P, const Kernel& K, const RhsParams& prm, Derivatives& D) {
  const std::size_t n = P.size();
  D.resize(n);
  CellList cells(K.support());
  cells.build(P.x.data(), P.z.data(), n);
  const double r2_max = K.support2();
  auto V = [&](std::size_t j) { return P.m[j] / P.rho[j]; };

  // Pass 1: renormalisation matrix B_i and <grad rho>_i^L, every particle.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double bxx = 0.0, bxz = 0.0, bzz = 0.0;
    Vec2 grad;  // sum_j (rho_j - rho_i) gradW_ij V_j
    cells.for_each_near(P.x[i], P.z[i], [&](std::size_t j) {
      if (j == i) return;
      const Vec2 r_ji{P.x[j] - P.x[i], P.z[j] - P.z[i]};
      const double r2 = dot(r_ji, r_ji);
      if (!(r2 < r2_max)) return;
      const Vec2 gradW = (-K.F(r2)) * r_ji;  // F (r_i - r_j)
      bxx += r_ji.x * gradW.x * V(j);
      bxz += r_ji.x * gradW.z * V(j);
      bzz += r_ji.z * gradW.z * V(j);
      grad = grad + ((P.rho[j] - P.rho[i]) * V(j)) * gradW;
    });
    // smallest eigenvalue of the symmetric 2 x 2 matrix B
    const double mean = 0.5 * (bxx + bzz), half = 0.5 * (bxx - bzz);
    const double lambda = mean - std::sqrt(half * half + bxz * bxz);
    D.lambda[i] = lambda;
    if (lambda >= prm.renorm_lambda_min) {  // L = B^-1
      const double det = bxx * bzz - bxz * bxz;
      D.grad_rho_x[i] = (bzz * grad.x - bxz * grad.z) / det;
      D.grad_rho_z[i] = (-bxz * grad.x + bxx * grad.z) / det;
    } else {  // ill-conditioned (free surface, few neighbours): L = I
      D.grad_rho_x[i] = grad.x;
      D.grad_rho_z[i] = grad.z;
    }
  }

  // Pass 2: continuity with the delta-term, momentum with viscosity, integrated particles.
  const double delta_hc = prm.delta * prm.h * prm.c0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P.kind[i])) {
      D.drho[i] = D.du[i] = D.dw[i] = 0.0;
      continue;
    }
    double divergence = 0.0;   // sum_j (u_j - u_i).gradW_ij V_j
    double diffusion = 0.0;    // sum_j Psi_ij.gradW_ij V_j
    Vec2 pressure;             // sum_j (p_j + p_i) gradW_ij V_j
    Vec2 viscous;              // -sum_j q_ij gradW_ij V_j (rhs.hpp: viscous_pressure)
    const Vec2 grad_i{D.grad_rho_x[i], D.grad_rho_z[i]};
    cells.for_each_near(P.x[i], P.z[i], [&](std::size_t j) {
      if (j == i) return;
      const Vec2 r_ji{P.x[j] - P.x[i], P.z[j] - P.z[i]};
      const double r2 = dot(r_ji, r_ji);
      if (!(r2 < r2_max)) return;
      const Vec2 gradW = (-K.F(r2)) * r_ji;
      const Vec2 u_ji{P.u[j] - P.u[i], P.w[j] - P.w[i]};
      const double Vj = V(j);
      divergence += dot(u_ji, gradW) * Vj;
      // Psi_ij = 2 (rho_j - rho_i) r_ji/|r_ji|^2 - (<grad rho>_i^L + <grad rho>_j^L)   (P3)
      const Vec2 grad_j{D.grad_rho_x[j], D.grad_rho_z[j]};
      const Vec2 psi = (2.0 * (P.rho[j] - P.rho[i]) / r2) * r_ji + (-1.0) * (grad_i + grad_j);
      diffusion += dot(psi, gradW) * Vj;
      pressure = pressure + ((P.p[j] + P.p[i]) * Vj) * gradW;
      const double q_ij = viscous_pressure(prm, dot(u_ji, r_ji), r2, P.rho[i], P.rho[j]);
      viscous = viscous + (-q_ij * Vj) * gradW;
    });
    const double rho_i = P.rho[i];
    D.drho[i] = -rho_i * divergence + delta_hc * diffusion;
    D.du[i] = (-pressure.x + viscous.x) / rho_i + prm.gx;
    D.dw[i] = (-pressure.z + viscous.z) / rho_i + prm.gz;
    if (prm.a_air_x) D.du[i] += prm.a_air_x[i], D.dw[i] += prm.a_air_z[i];
  }
}

}  // namespace hywave::sph

// The fast delta-SPH right-hand side (docs/design.md §7). Same equations as rhs_reference.cpp
// (see rhs.hpp), rearranged per pair with F_ij <= 0, r_ji = r_j - r_i, fv = F_ij V_j:
//   gradW_ij V_j = -fv r_ji,   r_ji.gradW_ij = -F r^2, so
//   continuity   -rho_i sum (u_ji.gradW) V_j      = rho_i sum fv (u_ji.r_ji)
//   delta-term   sum Psi_ij.gradW V_j             = -sum fv [2 (rho_j - rho_i)
//                                                          - (<grad rho>_i + <grad rho>_j).r_ji]
//   pressure     -(1/rho_i) sum (p_j + p_i) gradW V_j = (1/rho_i) sum fv (p_j + p_i) r_ji
//   viscosity    sum pi_ij gradW V_j              = -sum fv (u_ji.r_ji)/r^2 r_ji
// Pairs in the list but beyond the support (the skin) have F = 0 and add exactly zero.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sph/rhs.hpp"

namespace hywave::sph {

void FastRhs::build(const Particles& P, const CellList& cells, double radius,
                    const std::uint16_t* region) {
  const std::size_t n = P.size();
  if (cells.cell() < radius) throw std::invalid_argument("FastRhs: cells narrower than radius");
  if (n >= (std::size_t(1) << 32)) throw std::invalid_argument("FastRhs: too many particles");
  const double R2 = radius * radius;
  const double* __restrict x = P.x.data();
  const double* __restrict z = P.z.data();
  const std::size_t* __restrict ord = cells.order().data();
  offset_.resize(n + 1);
  offset_[0] = 0;
  // One scan of the candidates: each thread fills its own buffer for a contiguous block of
  // i, then copies it to its place (same list for any thread count).
  local_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    // per-thread buffers kept between builds (no reallocation in the steady state)
    std::vector<std::uint32_t>& local = local_[static_cast<std::size_t>(omp_get_thread_num())];
    local.clear();
    std::size_t i_begin = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (i_begin == n) i_begin = i;
      const double xi = x[i], zi = z[i];
      const std::size_t before = local.size();
      cells.for_each_near_row(xi, zi, [&](std::size_t k0, std::size_t k1) {
        for (std::size_t k = k0; k < k1; ++k) {
          const std::size_t j = ord[k];
          const double dx = x[j] - xi, dz = z[j] - zi;
          if (dx * dx + dz * dz < R2 && j != i && (!region || regions_meet(region[i], region[j])))
            local.push_back(static_cast<std::uint32_t>(j));
        }
      });
      offset_[i + 1] = local.size() - before;
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
      nbr_.resize(offset_[n]);
      F_.resize(offset_[n]);
    }
    if (i_begin < n) std::copy(local.begin(), local.end(), nbr_.begin() + offset_[i_begin]);
  }
}

void FastRhs::evaluate(const Particles& P, const Kernel& K, const RhsParams& prm,
                       Derivatives& D) {
  if (size() != P.size()) throw std::logic_error("FastRhs::evaluate: neighbour list is stale");
  const bool g = K.type() == KernelType::gaussian, art = prm.viscosity == Viscosity::artificial;
  if (g && art)
    evaluate_t<KernelType::gaussian, Viscosity::artificial>(P, K, prm, D);
  else if (g)
    evaluate_t<KernelType::gaussian, Viscosity::riemann>(P, K, prm, D);
  else if (art)
    evaluate_t<KernelType::wendland_c2, Viscosity::artificial>(P, K, prm, D);
  else
    evaluate_t<KernelType::wendland_c2, Viscosity::riemann>(P, K, prm, D);
}

template <KernelType T, Viscosity VISC>
void FastRhs::evaluate_t(const Particles& P, const Kernel& K, const RhsParams& prm,
                         Derivatives& D) {
  const std::size_t n = P.size();
  D.resize(n);
  vol_.resize(n);
  const double* __restrict x = P.x.data();
  const double* __restrict z = P.z.data();
  const double* __restrict u = P.u.data();
  const double* __restrict w = P.w.data();
  const double* __restrict rho = P.rho.data();
  const double* __restrict p = P.p.data();
  const std::uint32_t* __restrict nb = nbr_.data();
  const std::size_t* __restrict off = offset_.data();
  double* __restrict Fk = F_.data();
  double* __restrict V = vol_.data();
  double* __restrict gx = D.grad_rho_x.data();
  double* __restrict gz = D.grad_rho_z.data();
  const double r2_max = K.support2();
  std::size_t within = 0;

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) V[i] = P.m[i] / rho[i];

  // Pass 1: F_ij (stored), B_i and <grad rho>_i^L for every particle.
#pragma omp parallel for schedule(static) reduction(+ : within)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], zi = z[i], rhoi = rho[i];
    double bxx = 0.0, bxz = 0.0, bzz = 0.0, sx = 0.0, sz = 0.0;
    std::size_t inside = 0;
#pragma omp simd reduction(+ : bxx, bxz, bzz, sx, sz, inside)
    for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      const double dx = x[j] - xi, dz = z[j] - zi, r2 = dx * dx + dz * dz;
      const double F = K.template F_of<T>(r2);
      Fk[k] = F;
      inside += (r2 < r2_max);
      const double fv = F * V[j], fvr = fv * (rho[j] - rhoi);
      bxx -= fv * dx * dx;
      bxz -= fv * dx * dz;
      bzz -= fv * dz * dz;
      sx -= fvr * dx;
      sz -= fvr * dz;
    }
    within += inside;
    const double mean = 0.5 * (bxx + bzz), half = 0.5 * (bxx - bzz);
    const double lambda = mean - std::sqrt(half * half + bxz * bxz);
    D.lambda[i] = lambda;
    if (lambda >= prm.renorm_lambda_min) {  // L = B^-1
      const double inv_det = 1.0 / (bxx * bzz - bxz * bxz);
      gx[i] = (bzz * sx - bxz * sz) * inv_det;
      gz[i] = (bxx * sz - bxz * sx) * inv_det;
    } else {  // ill-conditioned: L = I
      gx[i] = sx;
      gz[i] = sz;
    }
  }
  mean_neighbours_ = n ? double(within) / double(n) : 0.0;

  // Pass 2: the paper's eq. (2) for integrated particles, reusing F_ij.
  const double delta_hc = prm.delta * prm.h * prm.c0;
  const ViscousPressure<VISC> q(prm);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P.kind[i])) {
      D.drho[i] = D.du[i] = D.dw[i] = 0.0;
      continue;
    }
    const double xi = x[i], zi = z[i], ui = u[i], wi = w[i], rhoi = rho[i];
    const double pi = p[i];
    const double gxi = gx[i], gzi = gz[i];
    double continuity = 0.0, diffusion = 0.0, px = 0.0, pz = 0.0;
#pragma omp simd reduction(+ : continuity, diffusion, px, pz)
    for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      const double dx = x[j] - xi, dz = z[j] - zi, r2 = dx * dx + dz * dz;
      const double fv = Fk[k] * V[j];
      const double ur = (u[j] - ui) * dx + (w[j] - wi) * dz;
      continuity += fv * ur;
      diffusion += fv * (2.0 * (rho[j] - rhoi) - ((gxi + gx[j]) * dx + (gzi + gz[j]) * dz));
      const double fp = fv * (p[j] + pi + q(ur, r2, rhoi, rho[j]));  // pressure and viscosity
      px += fp * dx;
      pz += fp * dz;
    }
    const double inv_rho = 1.0 / rhoi;
    D.drho[i] = rhoi * continuity - delta_hc * diffusion;
    D.du[i] = px * inv_rho + prm.gx;
    D.dw[i] = pz * inv_rho + prm.gz;
    if (prm.a_air_x) D.du[i] += prm.a_air_x[i], D.dw[i] += prm.a_air_z[i];
  }
}

}  // namespace hywave::sph

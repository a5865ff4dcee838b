// The frozen configuration (configuration.hpp). The sums are those of rhs_fast.cpp with
// the pair geometry read from the cache instead of recomputed:
//   gradW_ij V_j = -fv r_ji,  Psi_ij.gradW_ij V_j = -fv [2 (rho_j - rho_i)
//                                                     - (<grad rho>_i + <grad rho>_j).r_ji]
#include "sph/configuration.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hywave::sph {

void Configuration::form(const Particles& P, const Kernel& K, const RhsParams& prm,
                         const CellList& cells, const std::uint16_t* region) {
  if (cells.cell() < K.support()) throw std::logic_error("Configuration::form: cells too small");
  const bool g = K.type() == KernelType::gaussian;
  if (region)
    g ? form_t<KernelType::gaussian, true>(P, K, prm, cells, region)
      : form_t<KernelType::wendland_c2, true>(P, K, prm, cells, region);
  else
    g ? form_t<KernelType::gaussian, false>(P, K, prm, cells, region)
      : form_t<KernelType::wendland_c2, false>(P, K, prm, cells, region);
}

// Particle i's pairs within the support, compacted from its cells' candidates into b.j: their count
template <bool REGIONS>
inline std::size_t Configuration::select_pairs(const CellList& cells, const std::uint16_t* region,
                                               double r2_max, std::size_t i, double xi, double zi,
                                               std::size_t before, Buffer& b) const {
  const std::size_t* __restrict ord = cells.order().data();
  std::size_t m = 0;
  cells.for_each_near_row(xi, zi, [&](std::size_t k0, std::size_t k1) {
    // branch-free: every candidate is written, the count advances where it is inside
    b.j.resize(before + m + (k1 - k0));
    std::uint32_t* __restrict out = b.j.data() + before;
    const double* __restrict xs = xs_.data();
    const double* __restrict zs = zs_.data();
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t j = ord[k];
      const double dx = xs[k] - xi, dz = zs[k] - zi;
      out[m] = static_cast<std::uint32_t>(j);
      bool keep = (dx * dx + dz * dz < r2_max) & (j != i);
      if constexpr (REGIONS) keep = keep & regions_meet(region[i], region[j]);
      m += static_cast<std::size_t>(keep);
    }
  });
  return m;
}

// The m pairs' F, r_ji, F / r^2 into b, and B_i = -sum F V r_ji r_ji^T: one vectorised loop
template <KernelType T>
inline void Configuration::pair_factors(const Particles& P, const Kernel& K, double xi, double zi,
                                        std::size_t before, std::size_t m, Buffer& b, double& bxx,
                                        double& bxz, double& bzz) const {
  const double* __restrict x = P.x.data();
  const double* __restrict z = P.z.data();
  b.j.resize(before + m);
  b.fv.resize(before + m);
  b.rx.resize(before + m);
  b.rz.resize(before + m);
  b.fvr2.resize(before + m);
  const std::uint32_t* __restrict jj = b.j.data() + before;
  real* __restrict fv = b.fv.data() + before;
  real* __restrict rx = b.rx.data() + before;
  real* __restrict rz = b.rz.data() + before;
  real* __restrict fvr2 = b.fvr2.data() + before;
  const double* __restrict mass = P.m.data();
  const double* __restrict rho = P.rho.data();
#pragma omp simd reduction(+ : bxx, bxz, bzz)
  for (std::size_t q = 0; q < m; ++q) {
    const std::uint32_t j = jj[q];
    const double dx = x[j] - xi, dz = z[j] - zi, r2 = dx * dx + dz * dz;
    const double F = K.template F_of<T>(r2), f = F * (mass[j] / rho[j]);
    fv[q] = static_cast<real>(F);
    rx[q] = static_cast<real>(dx);
    rz[q] = static_cast<real>(dz);
    fvr2[q] = static_cast<real>(F / r2);
    bxx -= f * dx * dx;
    bxz -= f * dx * dz;
    bzz -= f * dz * dz;
  }
}

// Particle i's pairs appended to b, its 1/rho_i, V_i, lambda_i and L_i (B_i^-1, or I)
template <KernelType T, bool REGIONS>
inline void Configuration::form_particle(const Particles& P, const Kernel& K, const RhsParams& prm,
                                         const CellList& cells, const std::uint16_t* region,
                                         double r2_max, std::size_t i, Buffer& b) {
  const double xi = P.x[i], zi = P.z[i];
  double bxx = 0.0, bxz = 0.0, bzz = 0.0;
  const std::size_t before = b.j.size();
  // the candidates within the support (scalar: a compaction), then their kernel values
  // and the renormalisation sums in one vectorised loop
  const std::size_t m = select_pairs<REGIONS>(cells, region, r2_max, i, xi, zi, before, b);
  pair_factors<T>(P, K, xi, zi, before, m, b, bxx, bxz, bzz);
  off_[i + 1] = m;
  inv_rho_[i] = 1.0 / P.rho[i];
  vol_[i] = P.m[i] / P.rho[i];
  const double mean = 0.5 * (bxx + bzz), half = 0.5 * (bxx - bzz);
  const double lambda = mean - std::sqrt(half * half + bxz * bxz);
  lambda_[i] = lambda;
  if (lambda >= prm.renorm_lambda_min) {  // L = B^-1
    const double inv_det = 1.0 / (bxx * bzz - bxz * bxz);
    lxx_[i] = bzz * inv_det;
    lxz_[i] = -bxz * inv_det;
    lzz_[i] = bxx * inv_det;
  } else {  // ill-conditioned: L = I
    lxx_[i] = 1.0;
    lxz_[i] = 0.0;
    lzz_[i] = 1.0;
  }
}

// The per-particle arrays for n particles and one pair buffer per thread (capacity kept)
void Configuration::resize_per_particle(std::size_t n) {
  off_.resize(n + 1);
  lxx_.resize(n);
  lxz_.resize(n);
  lzz_.resize(n);
  lambda_.resize(n);
  inv_rho_.resize(n);
  vol_.resize(n);
  off_[0] = 0;
  local_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  xs_.resize(n);
  zs_.resize(n);
}

// One scan of the 3 x 3 cells around each particle: each thread appends the pairs of its
// contiguous block of i to its own buffers (kept between advection steps), then copies
// them to their place (the same cache for any thread count).
template <KernelType T, bool REGIONS>
void Configuration::form_t(const Particles& P, const Kernel& K, const RhsParams& prm,
                           const CellList& cells, const std::uint16_t* region) {
  const std::size_t n = P.size();
  if (n >= (std::size_t(1) << 32)) throw std::invalid_argument("Configuration: too many particles");
  const double* __restrict x = P.x.data();
  const double* __restrict z = P.z.data();
  const std::size_t* __restrict ord = cells.order().data();
  const double r2_max = K.support2();
  resize_per_particle(n);
#pragma omp parallel
  {
    // the candidates' positions contiguous in cell order: the scan below streams them
#pragma omp for schedule(static)
    for (std::size_t k = 0; k < n; ++k) {
      xs_[k] = x[ord[k]];
      zs_[k] = z[ord[k]];
    }
    Buffer& b = local_[static_cast<std::size_t>(omp_get_thread_num())];
    b.clear();
    std::size_t i_begin = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (i_begin == n) i_begin = i;
      form_particle<T, REGIONS>(P, K, prm, cells, region, r2_max, i, b);
    }
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i) off_[i + 1] += off_[i];
      const std::size_t np = off_[n];
      // capacity is kept between advection steps: no allocation in the steady state
      j_.resize(np);
      fv_.resize(np);
      rx_.resize(np);
      rz_.resize(np);
      fvr2_.resize(np);
    }
    if (i_begin < n) {
      const std::size_t o = off_[i_begin];
      std::copy(b.j.begin(), b.j.end(), j_.begin() + o);
      std::copy(b.fv.begin(), b.fv.end(), fv_.begin() + o);
      std::copy(b.rx.begin(), b.rx.end(), rx_.begin() + o);
      std::copy(b.rz.begin(), b.rz.end(), rz_.begin() + o);
      std::copy(b.fvr2.begin(), b.fvr2.end(), fvr2_.begin() + o);
    }
  }
}

void Configuration::evaluate(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  momentum(P, prm, D);
  continuity(P, prm, D);
}

void Configuration::momentum(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  if (size() != P.size()) throw std::logic_error("Configuration: formed for other particles");
  D.resize(P.size());
#pragma omp parallel
  momentum_shared(P, prm, D);
}

void Configuration::continuity(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  if (size() != P.size() || D.grad_rho_x.size() != P.size())
    throw std::logic_error("Configuration: formed for other particles");
#pragma omp parallel
  continuity_shared(P, prm, D);
}

void Configuration::momentum_shared(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  if (prm.viscosity == Viscosity::artificial)
    momentum_t<Viscosity::artificial>(P, prm, D);
  else
    momentum_t<Viscosity::riemann>(P, prm, D);
}

template <Viscosity VISC>
void Configuration::momentum_t(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  const std::size_t n = P.size();
  const double* __restrict u = P.u.data();
  const double* __restrict w = P.w.data();
  const double* __restrict rho = P.rho.data();
  const double* __restrict p = P.p.data();
  const std::size_t* __restrict off = off_.data();
  const std::uint32_t* __restrict nb = j_.data();
  const real* __restrict fv = fv_.data();
  const real* __restrict rx = rx_.data();
  const real* __restrict rz = rz_.data();
  const real* __restrict fvr2 = fvr2_.data();
  const double* __restrict V = vol_.data();
  double* __restrict gx = D.grad_rho_x.data();
  double* __restrict gz = D.grad_rho_z.data();
  const double alpha_hc = prm.alpha * prm.h * prm.c0;
  const ViscousPressure<VISC> q(prm);
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    // <grad rho>_i^L = L_i sum_j (rho_j - rho_i) gradW_ij V_j, every particle
    const double ui = u[i], wi = w[i], rhoi = rho[i];
    const double pi = p[i];
    double sx = 0.0, sz = 0.0, px = 0.0, pz = 0.0, vx = 0.0, vz = 0.0;
    const std::size_t k0 = off[i], k1 = off[i + 1];
    if (integrated(P.kind[i])) {
#pragma omp simd reduction(+ : sx, sz, px, pz, vx, vz)
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t j = nb[k];
        const double dx = rx[k], dz = rz[k], f = double(fv[k]) * V[j];
        const double fr = f * (rho[j] - rhoi);
        sx -= fr * dx;
        sz -= fr * dz;
        const double fp = f * (p[j] + pi);
        px += fp * dx;
        pz += fp * dz;
        const double ur = (u[j] - ui) * dx + (w[j] - wi) * dz;
        if constexpr (VISC == Viscosity::artificial) {  // q_ij = -alpha h c0 rho0 ur / r^2
          const double fpi = double(fvr2[k]) * V[j] * ur;
          vx += fpi * dx;
          vz += fpi * dz;
        } else {  // q_ij into the pair's pressure (rhs.hpp)
          const double fq = f * q(ur, dx * dx + dz * dz, rhoi, rho[j]);
          px += fq * dx;
          pz += fq * dz;
        }
      }
      // 1/rho_i of the forming, as V_j: m_i du_i/dt is then antisymmetric in the pair
      // (momentum exact over the sub-steps)
      const double inv_rho = inv_rho_[i];
      D.du[i] = px * inv_rho - alpha_hc * prm.rho0 * inv_rho * vx + prm.gx;
      D.dw[i] = pz * inv_rho - alpha_hc * prm.rho0 * inv_rho * vz + prm.gz;
      if (prm.a_air_x) D.du[i] += prm.a_air_x[i], D.dw[i] += prm.a_air_z[i];
    } else {
#pragma omp simd reduction(+ : sx, sz)
      for (std::size_t k = k0; k < k1; ++k) {
        const std::uint32_t j = nb[k];
        const double fr = double(fv[k]) * V[j] * (rho[j] - rhoi);
        sx -= fr * double(rx[k]);
        sz -= fr * double(rz[k]);
      }
      D.du[i] = D.dw[i] = 0.0;
    }
    gx[i] = lxx_[i] * sx + lxz_[i] * sz;
    gz[i] = lxz_[i] * sx + lzz_[i] * sz;
    D.lambda[i] = lambda_[i];
  }
}

void Configuration::continuity_shared(const Particles& P, const RhsParams& prm, Derivatives& D) const {
  const std::size_t n = P.size();
  const double* __restrict u = P.u.data();
  const double* __restrict w = P.w.data();
  const double* __restrict rho = P.rho.data();
  const std::size_t* __restrict off = off_.data();
  const std::uint32_t* __restrict nb = j_.data();
  const real* __restrict fv = fv_.data();
  const real* __restrict rx = rx_.data();
  const real* __restrict rz = rz_.data();
  const double* __restrict V = vol_.data();
  const double* __restrict gx = D.grad_rho_x.data();
  const double* __restrict gz = D.grad_rho_z.data();
  const double delta_hc = prm.delta * prm.h * prm.c0;
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P.kind[i])) {
      D.drho[i] = 0.0;
      continue;
    }
    const double ui = u[i], wi = w[i], rhoi = rho[i], gxi = gx[i], gzi = gz[i];
    double continuity = 0.0, diffusion = 0.0;
#pragma omp simd reduction(+ : continuity, diffusion)
    for (std::size_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      const double dx = rx[k], dz = rz[k], f = double(fv[k]) * V[j];
      continuity += f * ((u[j] - ui) * dx + (w[j] - wi) * dz);
      diffusion += f * (2.0 * (rho[j] - rhoi) - ((gxi + gx[j]) * dx + (gzi + gz[j]) * dz));
    }
    D.drho[i] = rhoi * continuity - delta_hc * diffusion;
  }
}

}  // namespace hywave::sph

#include "fnpf/laplace.hpp"

#include <cmath>
#include <stdexcept>

#include "fnpf/stencils.hpp"

namespace hywave::fnpf {

LaplaceSolver::LaplaceSolver(const SigmaGrid& grid, std::vector<double> h, std::vector<double> h_x,
                             std::vector<double> h_xx, SolverSettings settings)
    : g_(grid), h_(std::move(h)), hx_(std::move(h_x)), hxx_(std::move(h_xx)), s_(settings),
      n_(grid.nx * (grid.nz - 1)), nzu_(grid.nz - 1) {
  const int nodes = g_.nx * g_.nz;
  D_.assign(g_.nx, 0.0);
  eta_x_.assign(g_.nx, 0.0);
  sig_x_.assign(nodes, 0.0);
  sig_xx_.assign(nodes, 0.0);
  F_.assign(g_.columns() * g_.nz, 0.0);
  Fs_.assign(g_.columns() * g_.nz, 0.0);
  zeros_top_.assign(g_.nx, 0.0);
  b_.assign(n_, 0.0);
  x_.assign(n_, 0.0);
  gmres_ = std::make_unique<Gmres>(n_, s_.restart);
  std::vector<double> still(g_.nx, 0.0);
  set_surface(still.data());
  factorise_preconditioner(true);
}

void LaplaceSolver::set_surface(const double* eta) {
  const int nx = g_.nx, nz = g_.nz, a = g_.a;
  surface_.assign(eta, eta + nx);
  std::vector<double> e(g_.columns());
  for (int i = 0; i < nx; ++i) e[i + a] = eta[i];
  g_.fill_halo(e.data(), 1);
  std::vector<double> exx(nx);
  g_.ddx(e.data(), eta_x_.data(), g_.wx1);
  g_.ddx(e.data(), exx.data(), g_.wx2);
  for (int i = 0; i < nx; ++i) {
    D_[i] = eta[i] + h_[i];
    const double inv_D = 1.0 / D_[i];
    for (int j = 0; j < nz; ++j) {
      const double s = g_.sigma[j];
      // sigma = (z + h)/D: derivatives at fixed z (docs/design.md §2)
      const double sx = ((1.0 - s) * hx_[i] - s * eta_x_[i]) * inv_D;
      sig_x_[i * nz + j] = sx;
      sig_xx_[i * nz + j] =
          ((1.0 - s) * hxx_[i] - s * exx[i] - 2.0 * sx * (hx_[i] + eta_x_[i])) * inv_D;
    }
  }
}

void LaplaceSolver::apply(const double* x, const double* top, double* y) const {
  const int nx = g_.nx, nz = g_.nz, a = g_.a, cols = g_.columns(), w = 2 * a + 1;
  double* F = F_.data();
  double* Fs = Fs_.data();
  for (int i = 0; i < nx; ++i) {
    double* col = F + (i + a) * nz;
    for (int j = 0; j < nzu_; ++j) col[j] = x[i * nzu_ + j];
    col[nz - 1] = top[i];
  }
  g_.fill_halo(F, nz);
  // Phi_sigma at every node below the surface, halo columns included (for Phi_x,sigma)
  for (int c = 0; c < cols; ++c) {
    const double* col = F + c * nz;
    for (int j = 0; j < nzu_; ++j) {
      const SigmaStencil& st = g_.sten[j];
      const int r = static_cast<int>(st.d1.size());
      double s = 0.0;
      for (int k = 0; k < r; ++k) s += st.d1[k] * col[st.start + k];
      Fs[c * nz + j] = s;
    }
  }
  const double* wx1 = g_.wx1.data();
  const double* wx2 = g_.wx2.data();
  for (int i = 0; i < nx; ++i) {
    const int c = i + a;
    const double inv_D = 1.0 / D_[i];
    // bed row, (P12): (sigma_z + h_x sigma_x) Phi_s + h_x Phi_x = 0, sigma_x = h_x / D at sigma = 0
    {
      double phi_x = 0.0;
      for (int k = 0; k < w; ++k) phi_x += wx1[k] * F[(i + k) * nz];
      y[i * nzu_] = (1.0 + hx_[i] * hx_[i]) * inv_D * Fs[c * nz] + hx_[i] * phi_x;
    }
    for (int j = 1; j < nzu_; ++j) {
      const SigmaStencil& st = g_.sten[j];
      const int r = static_cast<int>(st.d2.size());
      double phi_xx = 0.0, phi_xs = 0.0, phi_ss = 0.0;
      for (int k = 0; k < w; ++k) {
        phi_xx += wx2[k] * F[(i + k) * nz + j];
        phi_xs += wx1[k] * Fs[(i + k) * nz + j];
      }
      const double* col = F + c * nz + st.start;
      for (int k = 0; k < r; ++k) phi_ss += st.d2[k] * col[k];
      const double sx = sig_x_[i * nz + j];
      y[i * nzu_ + j] = phi_xx + 2.0 * sx * phi_xs + (sx * sx + inv_D * inv_D) * phi_ss +
                        sig_xx_[i * nz + j] * Fs[c * nz + j];
    }
  }
}

void LaplaceSolver::apply_full(const std::vector<double>& Fin, std::vector<double>& y) const {
  const int nx = g_.nx, nz = g_.nz, a = g_.a;
  std::vector<double> x(n_), top(nx);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nzu_; ++j) x[i * nzu_ + j] = Fin[(i + a) * nz + j];
    top[i] = Fin[(i + a) * nz + nz - 1];
  }
  y.assign(n_, 0.0);
  apply(x.data(), top.data(), y.data());
}

// Second-order (3-point) discretisation of the operator, about still water (linearised)
// or about the current surface (used only when GMRES stalls).
void LaplaceSolver::serialize(Archive& a) {
  a.section("fnpf.laplace");
  a.expect(static_cast<std::int64_t>(n_), "the FNPF unknowns");
  a(surface_), a(pre_eta_);
  a(stats_.solves), a(stats_.iterations), a(stats_.max_iterations), a(stats_.refactorisations);
  if (!a.loading()) return;
  if ((!surface_.empty() && static_cast<int>(surface_.size()) != g_.nx) ||
      (!pre_eta_.empty() && static_cast<int>(pre_eta_.size()) != g_.nx))
    throw ArchiveError("checkpoint: an FNPF surface has the wrong node count");
  const std::vector<double> last = surface_;
  if (!pre_eta_.empty()) {
    set_surface(pre_eta_.data());
    factorise_preconditioner(false);
  }
  if (!last.empty()) set_surface(last.data());
}

void LaplaceSolver::factorise_preconditioner(bool linearised) {
  const int nx = g_.nx, nz = g_.nz;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(n_) * 15);
  const double dx = g_.dx;
  const double wx1[3] = {-0.5 / dx, 0.0, 0.5 / dx};
  const double wx2[3] = {1.0 / (dx * dx), -2.0 / (dx * dx), 1.0 / (dx * dx)};
  auto col_of = [&](int i) {  // column index of x-neighbour i (may be outside 0..nx-1)
    if (g_.periodic) return (i + nx) % nx;
    if (i < 0) return -i;
    if (i > nx - 1) return 2 * (nx - 1) - i;
    return i;
  };
  auto add = [&](int row, int i, int j, double v) {
    if (j >= nzu_) return;  // surface node: Dirichlet, not an unknown
    t.emplace_back(row, col_of(i) * nzu_ + j, v);
  };
  for (int i = 0; i < nx; ++i) {
    const double D = linearised ? h_[i] : D_[i];
    for (int j = 0; j < nzu_; ++j) {
      const int row = i * nzu_ + j;
      const double s = g_.sigma[j];
      const double sx = linearised ? (1.0 - s) * hx_[i] / D : sig_x_[i * nz + j];
      const double sxx = linearised ? ((1.0 - s) * hxx_[i] - 2.0 * sx * hx_[i]) / D
                                    : sig_xx_[i * nz + j];
      // 3-point sigma stencil: centred at interior levels, one-sided at the bed
      const int j0 = (j == 0) ? 0 : j - 1;
      std::vector<double> nodes = {g_.sigma[j0], g_.sigma[j0 + 1], g_.sigma[j0 + 2]};
      auto c = fornberg_weights(s, nodes, 2);
      if (j == 0) {
        const double cb = (1.0 + hx_[i] * hx_[i]) / D;
        for (int m = 0; m < 3; ++m) add(row, i, j0 + m, cb * c[1][m]);
        for (int k = 0; k < 3; ++k) add(row, i - 1 + k, 0, hx_[i] * wx1[k]);
        continue;
      }
      for (int k = 0; k < 3; ++k) add(row, i - 1 + k, j, wx2[k]);
      for (int m = 0; m < 3; ++m) {
        add(row, i, j0 + m, (sx * sx + 1.0 / (D * D)) * c[2][m] + sxx * c[1][m]);
        for (int k = 0; k < 3; ++k) add(row, i - 1 + k, j0 + m, 2.0 * sx * wx1[k] * c[1][m]);
      }
    }
  }
  Eigen::SparseMatrix<double> M(n_, n_);
  M.setFromTriplets(t.begin(), t.end());
  M.makeCompressed();
  // half-bandwidth nz + 1 with sigma-fastest ordering; periodic sides wrap around instead
  use_band_ = band_lu_.factorise(M, nz + 2);
  stats_.banded_preconditioner = use_band_;
  if (use_band_) return;
  lu_.compute(M);
  if (lu_.info() != Eigen::Success)
    throw std::runtime_error("FNPF: factorisation of the preconditioner failed (singular operator)");
}

bool LaplaceSolver::solve(const double* phi_s, std::vector<double>& Phi) {
  const int nx = g_.nx, nz = g_.nz, a = g_.a;
  apply(std::vector<double>(n_, 0.0).data(), phi_s, b_.data());
  for (double& v : b_) v = -v;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nzu_; ++j) x_[i * nzu_ + j] = Phi[(i + a) * nz + j];
  auto A = [this](const double* in, double* out) { apply(in, zeros_top_.data(), out); };
  auto Minv = [this](const double* in, double* out) {
    if (use_band_) return band_lu_.solve(in, out);
    Eigen::Map<const Eigen::VectorXd> v(in, n_);
    Eigen::Map<Eigen::VectorXd> z(out, n_);
    z = lu_.solve(v);
  };
  GmresResult r = gmres_->solve(A, Minv, b_, x_, s_.tolerance, s_.max_iterations);
  if (!r.converged) {
    pre_eta_ = surface_;
    factorise_preconditioner(false);
    ++stats_.refactorisations;
    r = gmres_->solve(A, Minv, b_, x_, s_.tolerance, s_.max_iterations);
  }
  ++stats_.solves;
  stats_.iterations += r.iterations;
  if (r.iterations > stats_.max_iterations) stats_.max_iterations = r.iterations;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nzu_; ++j) Phi[(i + a) * nz + j] = x_[i * nzu_ + j];
    Phi[(i + a) * nz + nz - 1] = phi_s[i];
  }
  g_.fill_halo(Phi.data(), nz);
  return r.converged;
}

void LaplaceSolver::surface_w(const std::vector<double>& Phi, double* w) const {
  const int nz = g_.nz, a = g_.a;
  const SigmaStencil& st = g_.sten[nz - 1];
  const int r = static_cast<int>(st.d1.size());
  for (int i = 0; i < g_.nx; ++i) {
    const double* col = Phi.data() + (i + a) * nz + st.start;
    double s = 0.0;
    for (int k = 0; k < r; ++k) s += st.d1[k] * col[k];
    w[i] = s / D_[i];
  }
}

void LaplaceSolver::velocities(const std::vector<double>& Phi, std::vector<double>& u,
                               std::vector<double>& w) const {
  const int nx = g_.nx, nz = g_.nz, a = g_.a, wd = 2 * a + 1;
  u.assign(nx * nz, 0.0);
  w.assign(nx * nz, 0.0);
  for (int i = 0; i < nx; ++i) {
    const double* colp = Phi.data() + (i + a) * nz;
    for (int j = 0; j < nz; ++j) {
      const SigmaStencil& st = g_.sten[j];
      const int r = static_cast<int>(st.d1.size());
      double ps = 0.0, px = 0.0;
      for (int k = 0; k < r; ++k) ps += st.d1[k] * colp[st.start + k];
      for (int k = 0; k < wd; ++k) px += g_.wx1[k] * Phi[(i + k) * nz + j];
      u[i * nz + j] = px + sig_x_[i * nz + j] * ps;   // (P34)
      w[i * nz + j] = ps / D_[i];                       // (P36)
    }
  }
}

}  // namespace hywave::fnpf

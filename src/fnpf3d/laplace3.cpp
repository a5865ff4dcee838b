#include "fnpf3d/laplace3.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"

namespace hywave::fnpf3d {

namespace {
// below this many nodes a loop runs on one thread (the team's start costs more)
constexpr int kParallelNodes = 1 << 14;
}  // namespace

Laplace3::Laplace3(const Grid3& grid, Bed bed, fnpf::SolverSettings settings, MultigridSettings mg)
    : g_(grid), bed_(std::move(bed)), s_(settings), mg_settings_(mg),
      n_(grid.nx * grid.ny * (grid.nz - 1)), nzu_(grid.nz - 1) {
  const std::size_t ns = grid.surface_nodes();
  for (const auto* v : {&bed_.h, &bed_.hx, &bed_.hy, &bed_.hxx, &bed_.hyy})
    if (v->size() != ns)
      throw ParameterError("depth", fmt::format("the bed has {} values for {} surface nodes", v->size(), ns));
  for (auto* v : {&D_, &inv_D_, &eta_x_, &eta_y_, &eta_xx_, &eta_yy_}) v->assign(ns, 0.0);
  for (auto* v : {&ax_, &bx_, &ay_, &by_, &c0_, &c1_}) v->assign(ns, 0.0);
  sigma_pad_ = grid.sigma();
  sigma_pad_.resize(grid.nz + V, 0.0);
  // (V values past the end: the last chunk of a column reads, and discards, beyond it)
  F_.assign(static_cast<std::size_t>(grid.columns()) * grid.nz + V, 0.0);
  Fs_.assign(F_.size(), 0.0);
  zeros_top_.assign(ns, 0.0);
  b_.assign(n_, 0.0);
  x_.assign(n_, 0.0);
  gmres_ = std::make_unique<ParallelGmres>(n_, s_.restart);
  const int nz = grid.nz;
  r_ = static_cast<int>(grid.sten()[0].d1.size());
  nzp_ = nz + V;
  w1_.assign(static_cast<std::size_t>(2 * r_ - 1) * nzp_, 0.0);
  w2_.assign(w1_.size(), 0.0);
  for (int k = 0; k < nzu_; ++k) {
    const fnpf::SigmaStencil& st = grid.sten()[k];
    for (int p = 0; p < r_; ++p) {
      const std::size_t at = static_cast<std::size_t>(st.start + p - k + r_ - 1) * nzp_ + k;
      w1_[at] = st.d1[p];
      if (k > 0) w2_[at] = st.d2[p];
    }
  }
  // offsets with a weight, per chunk: t = start + p - k + r - 1 over the chunk's levels
  auto ranges = [&](const std::vector<double>& W, int k_first) {
    std::vector<int> t;
    for (int k0 = k_first; k0 < nzu_; k0 += V) {
      int lo = 2 * r_ - 1, hi = 0;
      for (int tt = 0; tt < 2 * r_ - 1; ++tt)
        for (int v = 0; v < V; ++v)
          if (W[static_cast<std::size_t>(tt) * nzp_ + k0 + v] != 0.0) lo = std::min(lo, tt), hi = std::max(hi, tt + 1);
      t.push_back(lo), t.push_back(std::max(lo, hi));
    }
    return t;
  };
  t1_ = ranges(w1_, 0);
  t2_ = ranges(w2_, 1);
  pad_length_ = nz + 2 * r_ + V;
  std::vector<double> still(ns, 0.0);
  set_surface(still.data());
  build_preconditioner(nullptr);
}

void Laplace3::set_surface(const double* eta) {
  const int nx = g_.nx, ny = g_.ny, ns = nx * ny;
  surface_.assign(eta, eta + ns);
  std::vector<double> e;
  g_.to_halo(eta, e);
  g_.ddx(e.data(), eta_x_.data(), g_.gx.wx1);
  g_.ddx(e.data(), eta_xx_.data(), g_.gx.wx2);
  g_.ddy(e.data(), eta_y_.data(), g_.gy.wx1);
  g_.ddy(e.data(), eta_yy_.data(), g_.gy.wx2);
  // sigma = (z + h)/D: derivatives at fixed z (docs/design.md §2, with y as x), by column
  for (int n = 0; n < ns; ++n) {
    D_[n] = eta[n] + bed_.h[n];
    const double inv_D = 1.0 / D_[n];
    inv_D_[n] = inv_D;
    ax_[n] = bed_.hx[n] * inv_D, bx_[n] = (bed_.hx[n] + eta_x_[n]) * inv_D;
    ay_[n] = bed_.hy[n] * inv_D, by_[n] = (bed_.hy[n] + eta_y_[n]) * inv_D;
    c0_[n] = (bed_.hxx[n] + bed_.hyy[n]) * inv_D;
    c1_[n] = (bed_.hxx[n] + bed_.hyy[n] + eta_xx_[n] + eta_yy_[n]) * inv_D;
  }
}

void Laplace3::build_preconditioner(const std::vector<double>* eta) {
  ColumnGeometry geo;
  geo.D = bed_.h, geo.hx = bed_.hx, geo.hy = bed_.hy, geo.hxx = bed_.hxx, geo.hyy = bed_.hyy;
  const std::size_t ns = g_.surface_nodes();
  if (eta) {
    for (std::size_t n = 0; n < ns; ++n) geo.D[n] += (*eta)[n];
    geo.ex = eta_x_, geo.ey = eta_y_, geo.exx = eta_xx_, geo.eyy = eta_yy_;
  } else {
    for (auto* v : {&geo.ex, &geo.ey, &geo.exx, &geo.eyy}) v->assign(ns, 0.0);
  }
  mg_ = std::make_unique<Multigrid>(g_, geo, mg_settings_);
}

inline void Laplace3::copy_padded(const double* col, double* pad) const {
  double* __restrict p = pad + r_ - 1;
  for (int k = 0; k < g_.nz; ++k) p[k] = col[k];  // (a loop: a call to memmove costs more)
}

inline void Laplace3::sigma_chunk(const std::vector<double>& W, const std::vector<int>& t_range, int m,
                                  const double* col, int k0, double* out) const {
  // level k0 + v sums W[t][k0 + v] col[k0 + v - (r - 1) + t] over t: zero weights outside
  // the stencil add nothing, so each level's sum is its stencil's, in the stencil's order
  double acc[V] = {};
  for (int t = t_range[2 * m]; t < t_range[2 * m + 1]; ++t) {
    const double* __restrict wt = W.data() + static_cast<std::size_t>(t) * nzp_ + k0;
    const double* __restrict ct = col + k0 - (r_ - 1) + t;
    for (int v = 0; v < V; ++v) acc[v] += wt[v] * ct[v];
  }
  for (int v = 0; v < V; ++v) out[v] = acc[v];
}

void Laplace3::apply_column(int i, int j, double* pad, double* y) const {
  const int nz = g_.nz, a = g_.a, w = 2 * a + 1, cx = g_.cx, n = j * g_.nx + i;
  const int c = g_.col(i, j);
  const double* F = F_.data();
  const double* Fs = Fs_.data();
  const double* wx1 = g_.gx.wx1.data();
  const double* wx2 = g_.gx.wx2.data();
  const double* wy1 = g_.gy.wx1.data();
  const double* wy2 = g_.gy.wx2.data();
  const double hx = bed_.hx[n], hy = bed_.hy[n];
  // bed row (P12): (sigma_z + h_x sigma_x + h_y sigma_y) Phi_s + h_x Phi_x + h_y Phi_y = 0,
  // with sigma_x = h_x/D, sigma_y = h_y/D at sigma = 0
  double phi_x = 0.0, phi_y = 0.0;
  for (int m = 0; m < w; ++m) {
    phi_x += wx1[m] * F[static_cast<std::size_t>(c - a + m) * nz];
    phi_y += wy1[m] * F[static_cast<std::size_t>(c + (m - a) * cx) * nz];
  }
  y[0] = (1.0 + hx * hx + hy * hy) * inv_D_[n] * Fs[static_cast<std::size_t>(c) * nz] + hx * phi_x + hy * phi_y;
  // interior rows, V levels at a time: the x and y sums run over the stencil point outside
  // and the levels inside, each level's sum in the 2D model's order
  copy_padded(F + static_cast<std::size_t>(c) * nz, pad);
  const double ax = ax_[n], bx = bx_[n], ay = ay_[n], by = by_[n], c0 = c0_[n], c1 = c1_[n];
  const double iD2 = inv_D_[n] * inv_D_[n];
  const double* fs = Fs + static_cast<std::size_t>(c) * nz;
  for (int k0 = 1, chunk = 0; k0 < nzu_; k0 += V, ++chunk) {
    double pxx[V] = {}, pxs[V] = {}, pyy[V] = {}, pys[V] = {}, pss[V];
    for (int m = 0; m < w; ++m) {
      const double* __restrict Fx = F + static_cast<std::size_t>(c - a + m) * nz + k0;
      const double* __restrict Fsx = Fs + static_cast<std::size_t>(c - a + m) * nz + k0;
      const double* __restrict Fy = F + static_cast<std::size_t>(c + (m - a) * cx) * nz + k0;
      const double* __restrict Fsy = Fs + static_cast<std::size_t>(c + (m - a) * cx) * nz + k0;
      const double ax2 = wx2[m], ax1 = wx1[m], ay2 = wy2[m], ay1 = wy1[m];
      for (int v = 0; v < V; ++v) {
        pxx[v] += ax2 * Fx[v];
        pxs[v] += ax1 * Fsx[v];
        pyy[v] += ay2 * Fy[v];
        pys[v] += ay1 * Fsy[v];
      }
    }
    sigma_chunk(w2_, t2_, chunk, pad + r_ - 1, k0, pss);
    const double* sig = &sigma_pad_[k0];
    double out[V];
    for (int v = 0; v < V; ++v) {
      const double sx = ax - sig[v] * bx, sy = ay - sig[v] * by;
      const double css = sx * sx + sy * sy + iD2, cs = c0 - sig[v] * c1 - 2.0 * (sx * bx + sy * by);
      out[v] = pxx[v] + pyy[v] + 2.0 * sx * pxs[v] + 2.0 * sy * pys[v] + css * pss[v] + cs * fs[k0 + v];
    }
    const int nv = std::min(V, nzu_ - k0);
    for (int v = 0; v < nv; ++v) y[k0 + v] = out[v];
  }
}

void Laplace3::load_columns(const double* x, const double* top) const {
  const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
  double* F = F_.data();
#pragma omp parallel if (n_ >= kParallelNodes)
  {
    std::vector<double> pad(pad_length_, 0.0);
#pragma omp for schedule(static)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t n = static_cast<std::size_t>(j) * nx + i, c = g_.col(i, j);
        double* col = F + c * nz;
        copy_column(x + n * nzu_, col, nzu_);
        col[nz - 1] = top[n];
        // Phi_sigma below the surface (for Phi_xs, Phi_ys and the bed row); a halo
        // column is a copy of an interior one, and so is its Phi_sigma
        copy_padded(col, pad.data());
        double* fs = Fs_.data() + c * nz;
        for (int k0 = 0, chunk = 0; k0 < nzu_; k0 += V, ++chunk) {
          double d[V];
          sigma_chunk(w1_, t1_, chunk, pad.data() + r_ - 1, k0, d);
          const int nv = std::min(V, nzu_ - k0);
          for (int v = 0; v < nv; ++v) fs[k0 + v] = d[v];
        }
      }
  }
  g_.fill_halo(F, nz);
  g_.fill_halo(Fs_.data(), nz);
}

void Laplace3::apply(const double* x, const double* top, double* y) const {
  const int nx = g_.nx, ny = g_.ny;
  load_columns(x, top);
#pragma omp parallel if (n_ >= kParallelNodes)
  {
    std::vector<double> pad(pad_length_, 0.0);
#pragma omp for schedule(static)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        apply_column(i, j, pad.data(), y + static_cast<std::size_t>(j * nx + i) * nzu_);
  }
}

void Laplace3::apply_full(const std::vector<double>& Fin, std::vector<double>& y) const {
  const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
  std::vector<double> x(n_), top(g_.surface_nodes());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = j * nx + i;
      const double* col = Fin.data() + static_cast<std::size_t>(g_.col(i, j)) * nz;
      std::copy(col, col + nzu_, x.begin() + static_cast<std::size_t>(n) * nzu_);
      top[n] = col[nz - 1];
    }
  y.assign(n_, 0.0);
  apply(x.data(), top.data(), y.data());
}

bool Laplace3::solve(const double* phi_s, std::vector<double>& Phi) {
  const int nx = g_.nx, ny = g_.ny, nz = g_.nz;
  std::fill(x_.begin(), x_.end(), 0.0);
  apply(x_.data(), phi_s, b_.data());
  for (double& v : b_) v = -v;
#pragma omp parallel for schedule(static) if (n_ >= kParallelNodes)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double* col = Phi.data() + static_cast<std::size_t>(g_.col(i, j)) * nz;
      copy_column(col, x_.data() + static_cast<std::size_t>(j * nx + i) * nzu_, nzu_);
    }
  auto A = [this](const double* in, double* out) { apply(in, zeros_top_.data(), out); };
  auto Minv = [this](const double* in, double* out) { mg_->precondition(in, out); };
  fnpf::GmresResult r = gmres_->solve(A, Minv, b_, x_, s_.tolerance, s_.max_iterations);
  if (!r.converged) {  // the still-water multigrid is too far from this surface: rebuild it
    pre_eta_ = surface_;
    build_preconditioner(&pre_eta_);
    ++stats_.refactorisations;
    r = gmres_->solve(A, Minv, b_, x_, s_.tolerance, s_.max_iterations);
  }
  ++stats_.solves;
  stats_.iterations += r.iterations;
  stats_.max_iterations = std::max(stats_.max_iterations, r.iterations);
  last_iterations_ = r.iterations;
  last_residual_ = r.relative_residual;
#pragma omp parallel for schedule(static) if (n_ >= kParallelNodes)
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = j * nx + i;
      double* col = Phi.data() + static_cast<std::size_t>(g_.col(i, j)) * nz;
      copy_column(x_.data() + static_cast<std::size_t>(n) * nzu_, col, nzu_);
      col[nz - 1] = phi_s[n];
    }
  g_.fill_halo(Phi.data(), nz);
  return r.converged;
}

void Laplace3::surface_w(const std::vector<double>& Phi, double* w) const {
  const int nz = g_.nz;
  const fnpf::SigmaStencil& st = g_.sten()[nz - 1];
  const int r = static_cast<int>(st.d1.size());
  for (int j = 0; j < g_.ny; ++j)
    for (int i = 0; i < g_.nx; ++i) {
      const double* col = Phi.data() + static_cast<std::size_t>(g_.col(i, j)) * nz + st.start;
      double s = 0.0;
      for (int p = 0; p < r; ++p) s += st.d1[p] * col[p];
      w[j * g_.nx + i] = s / D_[j * g_.nx + i];
    }
}

void Laplace3::velocities(const std::vector<double>& Phi, std::vector<double>& u,
                          std::vector<double>& v, std::vector<double>& w) const {
  const int nx = g_.nx, nz = g_.nz, a = g_.a, wd = 2 * a + 1, cx = g_.cx;
  const std::size_t nodes = static_cast<std::size_t>(g_.surface_nodes()) * nz;
  u.assign(nodes, 0.0), v.assign(nodes, 0.0), w.assign(nodes, 0.0);
#pragma omp parallel for schedule(static) if (n_ >= kParallelNodes)
  for (int j = 0; j < g_.ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int n = j * nx + i, c = g_.col(i, j);
      const double* colp = Phi.data() + static_cast<std::size_t>(c) * nz;
      for (int k = 0; k < nz; ++k) {
        const fnpf::SigmaStencil& st = g_.sten()[k];
        const int r = static_cast<int>(st.d1.size());
        double ps = 0.0, px = 0.0, py = 0.0;
        for (int p = 0; p < r; ++p) ps += st.d1[p] * colp[st.start + p];
        for (int m = 0; m < wd; ++m) {
          px += g_.gx.wx1[m] * Phi[static_cast<std::size_t>(c - a + m) * nz + k];
          py += g_.gy.wx1[m] * Phi[static_cast<std::size_t>(c + (m - a) * cx) * nz + k];
        }
        const std::size_t q = static_cast<std::size_t>(n) * nz + k;
        const double s = g_.sigma()[k];
        u[q] = px + (ax_[n] - s * bx_[n]) * ps;  // (P34)
        v[q] = py + (ay_[n] - s * by_[n]) * ps;
        w[q] = ps / D_[n];           // (P36)
      }
    }
}

void Laplace3::serialize(Archive& a) {
  a.section("fnpf3d.laplace");
  a.expect(static_cast<std::int64_t>(n_), "the 3D FNPF unknowns");
  a(surface_), a(pre_eta_);
  a(stats_.solves), a(stats_.iterations), a(stats_.max_iterations), a(stats_.refactorisations);
  if (!a.loading()) return;
  const std::size_t ns = g_.surface_nodes();
  if ((!surface_.empty() && surface_.size() != ns) || (!pre_eta_.empty() && pre_eta_.size() != ns))
    throw ArchiveError("checkpoint: a 3D FNPF surface has the wrong node count");
  const std::vector<double> last = surface_;
  if (!pre_eta_.empty()) {
    set_surface(pre_eta_.data());
    build_preconditioner(&pre_eta_);
  }
  if (!last.empty()) set_surface(last.data());
}

}  // namespace hywave::fnpf3d

#include "fnpf3d/multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "fnpf/stencils.hpp"

namespace hywave::fnpf3d {

namespace {
// below this many nodes a level's loops run on one thread (the team's start costs more)
constexpr int kParallelNodes = 1 << 14;

// Node count of a line after halving, or 0 when it does not halve: walls keep both end
// nodes (n - 1 even), periodic lines need an even n.
int halved(int n, bool periodic) {
  if (periodic) return (n % 2 == 0 && n / 2 >= 4) ? n / 2 : 0;
  return ((n - 1) % 2 == 0 && (n - 1) / 2 + 1 >= 3) ? (n - 1) / 2 + 1 : 0;
}

// 1D transfer weights: (fine or coarse index, weight) pairs of one node
struct Tap {
  int q;
  double w;
};
// Full weighting onto coarse node I (factor 2: 1/4, 1/2, 1/4 about fine 2I, mirrored or
// wrapped; factor 1: injection)
int restriction_taps(int I, int r, int nf, bool periodic, Tap* t) {
  if (r == 1) return t[0] = {I, 1.0}, 1;
  t[0] = {map_index(2 * I - 1, nf, periodic), 0.25};
  t[1] = {2 * I, 0.5};
  t[2] = {map_index(2 * I + 1, nf, periodic), 0.25};
  return 3;
}
// Linear interpolation to fine node i from the coarse line of nc nodes
int prolongation_taps(int i, int r, int nc, bool periodic, Tap* t) {
  if (r == 1) return t[0] = {i, 1.0}, 1;
  if (i % 2 == 0) return t[0] = {i / 2, 1.0}, 1;
  t[0] = {(i - 1) / 2, 0.5};
  t[1] = {map_index((i + 1) / 2, nc, periodic), 0.5};
  return 2;
}

ColumnGeometry inject(const ColumnGeometry& f, int nxf, int nxc, int nyc, int rx, int ry) {
  ColumnGeometry c;
  auto pick = [&](const std::vector<double>& src, std::vector<double>& dst) {
    dst.resize(static_cast<std::size_t>(nxc) * nyc);
    for (int J = 0; J < nyc; ++J)
      for (int I = 0; I < nxc; ++I) dst[J * nxc + I] = src[(ry * J) * nxf + rx * I];
  };
  pick(f.D, c.D), pick(f.hx, c.hx), pick(f.hy, c.hy), pick(f.hxx, c.hxx), pick(f.hyy, c.hyy);
  pick(f.ex, c.ex), pick(f.ey, c.ey), pick(f.exx, c.exx), pick(f.eyy, c.eyy);
  return c;
}
}  // namespace

Multigrid::Multigrid(const Grid3& g, const ColumnGeometry& geo, MultigridSettings s)
    : nz_(g.nz), nzu_(g.nz - 1), s_(s) {
  const std::vector<double>& sig = g.sigma();
  sigma_ = sig;
  c1_.assign(3 * nz_, 0.0);
  c2_.assign(3 * nz_, 0.0);
  for (int k = 0; k < nzu_; ++k) {  // the 2D preconditioner's 3-point stencils (fnpf/laplace.cpp)
    const int j0 = k == 0 ? 0 : k - 1;
    auto c = fnpf::fornberg_weights(sig[k], {sig[j0], sig[j0 + 1], sig[j0 + 2]}, 2);
    for (int m = 0; m < 3; ++m) {
      if (k == 0) c1b_[m] = c[1][m];
      c1_[3 * k + m] = c[1][m];
      c2_[3 * k + m] = c[2][m];
    }
  }
  Level L0;
  L0.nx = g.nx, L0.ny = g.ny, L0.px = g.periodic_x(), L0.py = g.periodic_y();
  L0.dx = g.dx, L0.dy = g.dy, L0.geo = geo;
  levels_.push_back(std::move(L0));
  for (;;) {
    Level& F = levels_.back();
    if (F.columns() <= s_.coarsest_columns) break;
    const int hx = halved(F.nx, F.px), hy = halved(F.ny, F.py);
    // coarsen a direction unless it is already twice as coarse as the other, which can
    const bool cx = hx > 0 && (F.dx <= 1.5 * F.dy || hy == 0);
    const bool cy = hy > 0 && (F.dy <= 1.5 * F.dx || hx == 0);
    if (!cx && !cy) break;
    F.rx = cx ? 2 : 1, F.ry = cy ? 2 : 1;
    Level C;
    C.nx = cx ? hx : F.nx, C.ny = cy ? hy : F.ny, C.px = F.px, C.py = F.py;
    C.dx = F.dx * F.rx, C.dy = F.dy * F.ry;
    C.geo = inject(F.geo, F.nx, C.nx, C.ny, F.rx, F.ry);
    levels_.push_back(std::move(C));
  }
  for (Level& L : levels_) {
    build_level(L);
    factor_columns(L);
  }
  lu_.compute(matrix(levels() - 1));
  if (lu_.info() != Eigen::Success)
    throw UnstableError("the multigrid's coarsest-level factorisation failed (singular operator)", 0.0,
                        fmt::format("3D FNPF, coarsest grid {} x {} x {}", levels_.back().nx,
                                    levels_.back().ny, nz_),
                        "check the bathymetry (h > 0 everywhere) and the grid");
  coarse_b_.resize(static_cast<Eigen::Index>(levels_.back().columns()) * nzu_);
  coarse_x_.resize(coarse_b_.size());
}

void Multigrid::build_level(Level& L) const {
  const int nx = L.nx, ny = L.ny, n = L.columns(), nz = nz_;
  L.ie.resize(nx), L.iw.resize(nx), L.jn.resize(ny), L.js.resize(ny);
  for (int i = 0; i < nx; ++i) L.ie[i] = map_index(i + 1, nx, L.px), L.iw[i] = map_index(i - 1, nx, L.px);
  for (int j = 0; j < ny; ++j) L.jn[j] = map_index(j + 1, ny, L.py), L.js[j] = map_index(j - 1, ny, L.py);
  for (auto* v : {&L.b0, &L.b1, &L.b2, &L.bx, &L.by, &L.f, &L.u0}) v->assign(n, 0.0);
  for (auto* v : {&L.lo, &L.di, &L.up, &L.ex, &L.ey}) v->assign(static_cast<std::size_t>(n) * nz, 0.0f);
  for (auto* v : {&L.inv_piv, &L.x, &L.b, &L.r}) v->assign(static_cast<std::size_t>(n) * nz, 0.0);
  const double idx2 = 1.0 / (L.dx * L.dx), idy2 = 1.0 / (L.dy * L.dy);
  const ColumnGeometry& G = L.geo;
  for (int c = 0; c < n; ++c) {
    const double D = G.D[c], hx = G.hx[c], hy = G.hy[c];
    // bed row (sigma = 0, sigma_x = h_x/D): (1 + h_x^2 + h_y^2)/D Phi_s + h_x Phi_x + h_y Phi_y
    const double cb = (1.0 + hx * hx + hy * hy) / D;
    L.b0[c] = cb * c1b_[0], L.b1[c] = cb * c1b_[1], L.b2[c] = cb * c1b_[2];
    L.bx[c] = hx * 0.5 / L.dx, L.by[c] = hy * 0.5 / L.dy;
    for (int k = 1; k < nzu_; ++k) {
      const double s = sigma_[k];
      const double sx = ((1.0 - s) * hx - s * G.ex[c]) / D, sy = ((1.0 - s) * hy - s * G.ey[c]) / D;
      const double sxx = ((1.0 - s) * G.hxx[c] - s * G.exx[c] - 2.0 * sx * (hx + G.ex[c])) / D;
      const double syy = ((1.0 - s) * G.hyy[c] - s * G.eyy[c] - 2.0 * sy * (hy + G.ey[c])) / D;
      const double css = sx * sx + sy * sy + 1.0 / (D * D), cs = sxx + syy;
      const double* w1 = &c1_[3 * k];
      const double* w2 = &c2_[3 * k];
      const std::size_t q = static_cast<std::size_t>(c) * nz + k;
      L.lo[q] = static_cast<float>(css * w2[0] + cs * w1[0]);
      L.di[q] = static_cast<float>(css * w2[1] + cs * w1[1] - 2.0 * idx2 - 2.0 * idy2);
      L.up[q] = static_cast<float>(css * w2[2] + cs * w1[2]);
      L.ex[q] = static_cast<float>(sx / L.dx);  // 2 sigma_x times the centred 1/(2 dx)
      L.ey[q] = static_cast<float>(sy / L.dy);
    }
  }
}

void Multigrid::factor_columns(Level& L) const {
  // Row 0 (bed) has entries at levels 0, 1, 2: row 1 eliminates the third, then the column
  // is tridiagonal (Thomas algorithm, no pivoting: the rows are diagonally dominant enough
  // for smooth beds; a vanishing pivot is reported).
  const int nz = nz_;
  for (int c = 0; c < L.columns(); ++c) {
    const std::size_t base = static_cast<std::size_t>(c) * nz;
    const double f = nzu_ >= 3 ? L.b2[c] / L.up[base + 1] : 0.0;
    L.f[c] = f;
    L.u0[c] = L.b1[c] - f * L.di[base + 1];
    double piv = L.b0[c] - f * L.lo[base + 1];
    for (int k = 0; k < nzu_; ++k) {
      if (k > 0) {
        const double u_prev = k == 1 ? L.u0[c] : L.up[base + k - 1];
        const double l = L.lo[base + k] * L.inv_piv[base + k - 1];  // as the solve forms it
        piv = L.di[base + k] - l * u_prev;
      }
      if (!(std::abs(piv) > 1e-300) || !std::isfinite(piv))
        throw UnstableError("a vanishing pivot in the multigrid's vertical line solve", 0.0,
                            fmt::format("3D FNPF, column {} of a {} x {} level", c, L.nx, L.ny),
                            "check the bathymetry (h > 0, smooth) and the sigma levels");
      L.inv_piv[base + k] = 1.0 / piv;
    }
  }
}

template <int B>
void Multigrid::solve_columns(const Level& L, const int* c, double* const* g) const {
  const double* ip[B];
  const float *lo[B], *up[B];
  for (int b = 0; b < B; ++b) {
    const std::size_t base = static_cast<std::size_t>(c[b]) * nz_;
    lo[b] = &L.lo[base], ip[b] = &L.inv_piv[base], up[b] = &L.up[base];
    if (nzu_ >= 3) g[b][0] -= L.f[c[b]] * g[b][1];
  }
  for (int k = 1; k < nzu_; ++k)
    for (int b = 0; b < B; ++b) g[b][k] -= (lo[b][k] * ip[b][k - 1]) * g[b][k - 1];
  for (int b = 0; b < B; ++b) g[b][nzu_ - 1] *= ip[b][nzu_ - 1];
  for (int k = nzu_ - 2; k >= 1; --k)
    for (int b = 0; b < B; ++b) g[b][k] = (g[b][k] - up[b][k] * g[b][k + 1]) * ip[b][k];
  for (int b = 0; b < B; ++b) g[b][0] = (g[b][0] - L.u0[c[b]] * g[b][1]) * ip[b][0];
}

void Multigrid::residual(const Level& L, const double* x, const double* b, double* y, bool colour_0_only) const {
  const int nx = L.nx, nz = nz_, step = colour_0_only ? 2 : 1;
  const double idx2 = 1.0 / (L.dx * L.dx), idy2 = 1.0 / (L.dy * L.dy);
#pragma omp parallel for schedule(static) if (L.columns() * nz >= kParallelNodes)
  for (int j = 0; j < L.ny; ++j)
    for (int i = colour_0_only ? j % 2 : 0; i < nx; i += step) {
      const int c = j * nx + i;
      const std::size_t base = static_cast<std::size_t>(c) * nz;
      const double* P = x + base;
      const double* E = x + static_cast<std::size_t>(j * nx + L.ie[i]) * nz;
      const double* W = x + static_cast<std::size_t>(j * nx + L.iw[i]) * nz;
      const double* N = x + static_cast<std::size_t>(L.jn[j] * nx + i) * nz;
      const double* S = x + static_cast<std::size_t>(L.js[j] * nx + i) * nz;
      double* out = y + base;
      const double* bb = b ? b + base : nullptr;
      const double v0 = L.b0[c] * P[0] + L.b1[c] * P[1] + L.b2[c] * P[2] +
                        L.bx[c] * (E[0] - W[0]) + L.by[c] * (N[0] - S[0]);
      out[0] = bb ? bb[0] - v0 : v0;
      for (int k = 1; k < nzu_; ++k) {
        const double* w = &c1_[3 * k];
        const double dew = w[0] * (E[k - 1] - W[k - 1]) + w[1] * (E[k] - W[k]) + w[2] * (E[k + 1] - W[k + 1]);
        const double dns = w[0] * (N[k - 1] - S[k - 1]) + w[1] * (N[k] - S[k]) + w[2] * (N[k + 1] - S[k + 1]);
        const double v = L.lo[base + k] * P[k - 1] + L.di[base + k] * P[k] + L.up[base + k] * P[k + 1] +
                         idx2 * (E[k] + W[k]) + idy2 * (N[k] + S[k]) + L.ex[base + k] * dew +
                         L.ey[base + k] * dns;
        out[k] = bb ? bb[k] - v : v;
      }
      out[nz - 1] = 0.0;
    }
}

void Multigrid::relax_row(Level& L, int j, int colour, bool zero_start) const {
  const int nx = L.nx, nz = nz_;
  const double idx2 = 1.0 / (L.dx * L.dx), idy2 = 1.0 / (L.dy * L.dy);
  double* x = L.x.data();
  constexpr int B = 4;
  int cs[B];
  double* gs[B];
  int m = 0;
  for (int i = (j + colour) % 2; i < nx; i += 2) {
    const int c = j * nx + i;
    const std::size_t base = static_cast<std::size_t>(c) * nz;
    const double* E = x + static_cast<std::size_t>(j * nx + L.ie[i]) * nz;
    const double* W = x + static_cast<std::size_t>(j * nx + L.iw[i]) * nz;
    const double* N = x + static_cast<std::size_t>(L.jn[j] * nx + i) * nz;
    const double* S = x + static_cast<std::size_t>(L.js[j] * nx + i) * nz;
    const double* bb = &L.b[base];
    double* g = x + base;  // the column's right-hand side, then its new values, in place
    if (zero_start) {  // the neighbours are zero
      for (int k = 0; k < nzu_; ++k) g[k] = bb[k];
    } else {
      g[0] = bb[0] - L.bx[c] * (E[0] - W[0]) - L.by[c] * (N[0] - S[0]);
      for (int k = 1; k < nzu_; ++k) {
        const double* w = &c1_[3 * k];
        const double dew = w[0] * (E[k - 1] - W[k - 1]) + w[1] * (E[k] - W[k]) + w[2] * (E[k + 1] - W[k + 1]);
        const double dns = w[0] * (N[k - 1] - S[k - 1]) + w[1] * (N[k] - S[k]) + w[2] * (N[k + 1] - S[k + 1]);
        g[k] = bb[k] - idx2 * (E[k] + W[k]) - idy2 * (N[k] + S[k]) - L.ex[base + k] * dew -
               L.ey[base + k] * dns;
      }
    }
    // a column of this colour has neighbours of the other colour only (also across a
    // periodic seam with an even node count), so its solve may wait for the batch
    cs[m] = c, gs[m] = g;
    if (++m == B) solve_columns<B>(L, cs, gs), m = 0;
  }
  for (int q = 0; q < m; ++q) solve_columns<1>(L, cs + q, gs + q);
}

void Multigrid::smooth(Level& L, bool zero_start) const {
  // the rows of one colour are independent unless a periodic y line of odd length puts
  // two rows of the same colour side by side across the seam (then the rows go in order)
  const bool rows_apart = !(L.py && L.ny % 2 != 0);
  const bool team = rows_apart && L.columns() * nz_ >= kParallelNodes;
  for (int colour = 0; colour < 2; ++colour) {
    const bool zero = zero_start && colour == 0;
#pragma omp parallel for schedule(static) if (team)
    for (int j = 0; j < L.ny; ++j) relax_row(L, j, colour, zero);
  }
}

bool Multigrid::red_black(const Level& L) {
  return !(L.px && L.nx % 2 != 0) && !(L.py && L.ny % 2 != 0);
}

void Multigrid::restrict_to(const Level& F, Level& C, bool colour_0_only) const {
  const int nz = nz_;
#pragma omp parallel for schedule(static) if (F.columns() * nz >= kParallelNodes)
  for (int J = 0; J < C.ny; ++J) {
    Tap tx[3], ty[3];
    const int my = restriction_taps(J, F.ry, F.ny, F.py, ty);
    for (int I = 0; I < C.nx; ++I) {
      const int mx = restriction_taps(I, F.rx, F.nx, F.px, tx);
      double* out = &C.b[static_cast<std::size_t>(J * C.nx + I) * nz];
      std::fill(out, out + nz, 0.0);
      for (int p = 0; p < my; ++p)
        for (int q = 0; q < mx; ++q) {
          if (colour_0_only && (ty[p].q + tx[q].q) % 2 != 0) continue;
          const double w = ty[p].w * tx[q].w;
          const double* src = &F.r[static_cast<std::size_t>(ty[p].q * F.nx + tx[q].q) * nz];
          for (int k = 0; k < nzu_; ++k) out[k] += w * src[k];
        }
    }
  }
}

void Multigrid::prolong_add(const Level& C, Level& F) const {
  const int nz = nz_;
#pragma omp parallel for schedule(static) if (F.columns() * nz >= kParallelNodes)
  for (int j = 0; j < F.ny; ++j) {
    Tap tx[2], ty[2];
    const int my = prolongation_taps(j, F.ry, C.ny, F.py, ty);
    for (int i = 0; i < F.nx; ++i) {
      const int mx = prolongation_taps(i, F.rx, C.nx, F.px, tx);
      double* out = &F.x[static_cast<std::size_t>(j * F.nx + i) * nz];
      for (int p = 0; p < my; ++p)
        for (int q = 0; q < mx; ++q) {
          const double w = ty[p].w * tx[q].w;
          const double* src = &C.x[static_cast<std::size_t>(ty[p].q * C.nx + tx[q].q) * nz];
          for (int k = 0; k < nzu_; ++k) out[k] += w * src[k];
        }
    }
  }
}

void Multigrid::coarsest_solve(Level& L) {
  for (int c = 0; c < L.columns(); ++c)
    for (int k = 0; k < nzu_; ++k) coarse_b_[c * nzu_ + k] = L.b[static_cast<std::size_t>(c) * nz_ + k];
  coarse_x_ = lu_.solve(coarse_b_);
  for (int c = 0; c < L.columns(); ++c)
    for (int k = 0; k < nzu_; ++k) L.x[static_cast<std::size_t>(c) * nz_ + k] = coarse_x_[c * nzu_ + k];
}

void Multigrid::vcycle(int l) {
  Level& L = levels_[l];
  if (l + 1 == levels()) return coarsest_solve(L);
  // Two shortcuts of the plain cycle: the first sweep starts from zero by itself (the
  // surface level nz-1 of x stays zero: no sweep writes it), and after a sweep the residual
  // at the colour-1 columns is zero (their line solves satisfy their rows given colour-0
  // neighbours that have not changed since), so only the colour-0 columns' is computed.
  const bool fast = !s_.reference_cycle && s_.pre_sweeps > 0 && red_black(L);
  if (!fast) std::fill(L.x.begin(), L.x.end(), 0.0);
  for (int s = 0; s < s_.pre_sweeps; ++s) smooth(L, fast && s == 0);
  residual(L, L.x.data(), L.b.data(), L.r.data(), fast);
  restrict_to(L, levels_[l + 1], fast);
  vcycle(l + 1);
  prolong_add(levels_[l + 1], L);
  for (int s = 0; s < s_.post_sweeps; ++s) smooth(L);
}

void Multigrid::precondition(const double* r, double* z) {
  Level& L = levels_[0];
#pragma omp parallel for schedule(static) if (L.columns() * nz_ >= kParallelNodes)
  for (int c = 0; c < L.columns(); ++c) {
    double* b = &L.b[static_cast<std::size_t>(c) * nz_];
    copy_column(r + static_cast<std::size_t>(c) * nzu_, b, nzu_);
    b[nzu_] = 0.0;
  }
  vcycle(0);
#pragma omp parallel for schedule(static) if (L.columns() * nz_ >= kParallelNodes)
  for (int c = 0; c < L.columns(); ++c) {
    const double* x = &L.x[static_cast<std::size_t>(c) * nz_];
    copy_column(x, z + static_cast<std::size_t>(c) * nzu_, nzu_);
  }
}

void Multigrid::apply(int level, const double* x, double* y) const {
  const Level& L = levels_.at(level);
  const std::size_t n = static_cast<std::size_t>(L.columns()) * nz_;
  std::vector<double> xin(n, 0.0), out(n, 0.0);
  for (int c = 0; c < L.columns(); ++c)
    for (int k = 0; k < nzu_; ++k) xin[static_cast<std::size_t>(c) * nz_ + k] = x[c * nzu_ + k];
  residual(L, xin.data(), nullptr, out.data());
  for (int c = 0; c < L.columns(); ++c)
    for (int k = 0; k < nzu_; ++k) y[c * nzu_ + k] = out[static_cast<std::size_t>(c) * nz_ + k];
}

Eigen::SparseMatrix<double> Multigrid::matrix(int level) const {
  const Level& L = levels_.at(level);
  const int nx = L.nx, n = L.columns() * nzu_;
  const double idx2 = 1.0 / (L.dx * L.dx), idy2 = 1.0 / (L.dy * L.dy);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(n) * 19);
  auto add = [&](int row, int col, int k, double v) {
    if (k < nzu_) t.emplace_back(row, col * nzu_ + k, v);  // level nz-1: Dirichlet, no unknown
  };
  for (int j = 0; j < L.ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = j * nx + i, e = j * nx + L.ie[i], w = j * nx + L.iw[i];
      const int no = L.jn[j] * nx + i, so = L.js[j] * nx + i;
      const int r0 = c * nzu_;
      add(r0, c, 0, L.b0[c]), add(r0, c, 1, L.b1[c]), add(r0, c, 2, L.b2[c]);
      add(r0, e, 0, L.bx[c]), add(r0, w, 0, -L.bx[c]), add(r0, no, 0, L.by[c]), add(r0, so, 0, -L.by[c]);
      for (int k = 1; k < nzu_; ++k) {
        const std::size_t q = static_cast<std::size_t>(c) * nz_ + k;
        const int row = r0 + k;
        add(row, c, k - 1, L.lo[q]), add(row, c, k, L.di[q]), add(row, c, k + 1, L.up[q]);
        add(row, e, k, idx2), add(row, w, k, idx2), add(row, no, k, idy2), add(row, so, k, idy2);
        for (int m = 0; m < 3; ++m) {
          const double wm = c1_[3 * k + m];
          add(row, e, k - 1 + m, L.ex[q] * wm), add(row, w, k - 1 + m, -L.ex[q] * wm);
          add(row, no, k - 1 + m, L.ey[q] * wm), add(row, so, k - 1 + m, -L.ey[q] * wm);
        }
      }
    }
  Eigen::SparseMatrix<double> M(n, n);
  M.setFromTriplets(t.begin(), t.end());
  M.makeCompressed();
  return M;
}

}  // namespace hywave::fnpf3d

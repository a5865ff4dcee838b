#include "fnpf3d/grid3.hpp"

#include <algorithm>
#include <fmt/format.h>

#include "core/error.hpp"

namespace hywave::fnpf3d {

namespace {
fnpf::SigmaGrid make_line(const char* name, double lo, double hi, int n, Side sides, int nz,
                          int order, bool clustered, double stretch) {
  if (order < 2 || order % 2 != 0 || order > 10)
    throw ParameterError("order", fmt::format("the FD order is {}; it must be even, 2 to 10", order));
  if (n < order + 1)
    throw ParameterError(name, fmt::format("{} = {} nodes; order {} needs at least {} per "
                                           "horizontal direction (raise {} or lower the order)",
                                           name, n, order, order + 1, name));
  if (nz < 3) throw ParameterError("nz", fmt::format("nz = {}; at least 3 sigma levels", nz));
  if (!(hi > lo)) throw ParameterError(name, fmt::format("the domain is empty ({} to {} m)", lo, hi));
  return fnpf::SigmaGrid(lo, hi, n, nz, sides == Side::periodic, order, clustered, stretch);
}
}  // namespace

int map_index(int q, int n, bool periodic) {
  if (periodic) return ((q % n) + n) % n;
  if (q < 0) return -q;
  if (q > n - 1) return 2 * (n - 1) - q;
  return q;
}

Grid3::Grid3(double x_min, double x_max, int nx_, Side x_sides, double y_min, double y_max,
             int ny_, Side y_sides, int nz_, int order, bool clustered, double stretch)
    : gx(make_line("nx", x_min, x_max, nx_, x_sides, nz_, order, clustered, stretch)),
      gy(make_line("ny", y_min, y_max, ny_, y_sides, nz_, order, clustered, stretch)),
      nx(nx_), ny(ny_), nz(nz_), a(order / 2), cx(nx_ + order), cy(ny_ + order),
      dx(gx.dx), dy(gy.dx) {}

void Grid3::fill_halo(double* f, int width) const {
  const std::size_t w = width;
  // rows are independent; a thin array is not worth the threads' start
#pragma omp parallel for schedule(static) if (static_cast<long>(ny) * cx * width >= (1 << 15))
  for (int j = 0; j < ny; ++j) {
    double* row = f + static_cast<std::size_t>(j + a) * cx * w;
    for (int k = 1; k <= a; ++k) {
      const int sl = map_index(-k, nx, gx.periodic) + a, sr = map_index(nx - 1 + k, nx, gx.periodic) + a;
      std::copy(row + sl * w, row + (sl + 1) * w, row + (a - k) * w);
      std::copy(row + sr * w, row + (sr + 1) * w, row + (a + nx - 1 + k) * w);
    }
  }
  const std::size_t row_len = static_cast<std::size_t>(cx) * w;
  for (int k = 1; k <= a; ++k) {
    const int sl = map_index(-k, ny, gy.periodic) + a, sr = map_index(ny - 1 + k, ny, gy.periodic) + a;
    std::copy(f + sl * row_len, f + (sl + 1) * row_len, f + (a - k) * row_len);
    std::copy(f + sr * row_len, f + (sr + 1) * row_len, f + (a + ny - 1 + k) * row_len);
  }
}

void Grid3::to_halo(const double* s, std::vector<double>& halo) const {
  halo.assign(columns(), 0.0);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) halo[col(i, j)] = s[j * nx + i];
  fill_halo(halo.data(), 1);
}

void Grid3::ddx(const double* f, double* out, const std::vector<double>& w) const {
  const int n = 2 * a + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double* p = f + col(i, j) - a;
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += w[k] * p[k];
      out[j * nx + i] = s;
    }
}

void Grid3::ddy(const double* f, double* out, const std::vector<double>& w) const {
  const int n = 2 * a + 1;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double* p = f + col(i, j) - a * cx;
      double s = 0.0;
      for (int k = 0; k < n; ++k) s += w[k] * p[k * cx];
      out[j * nx + i] = s;
    }
}

}  // namespace hywave::fnpf3d

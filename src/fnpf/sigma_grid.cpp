#include "fnpf/sigma_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fnpf/stencils.hpp"

namespace hywave::fnpf {

SigmaGrid::SigmaGrid(double x_min_, double x_max_, int nx_, int nz_, bool periodic_, int order_,
                     bool clustered, double stretch)
    : nx(nx_), nz(nz_), a(order_ / 2), order(order_), periodic(periodic_), x_min(x_min_) {
  if (nx < order + 1 || nz < 3) throw std::invalid_argument("SigmaGrid: too few points");
  // Periodic: x_max is the image of x_min (not a node). Walls: both ends are nodes.
  dx = periodic ? (x_max_ - x_min_) / nx : (x_max_ - x_min_) / (nx - 1);
  sigma.resize(nz);
  for (int j = 0; j < nz; ++j) {
    const double s = static_cast<double>(j) / (nz - 1);
    // Clustering toward the surface, where the vertical structure of short waves lives:
    // sigma = sin(s * theta)/sin(theta) with theta in (0, pi/2] (theta -> 0: uniform).
    if (clustered && stretch > 0) {
      const double theta = std::min(stretch, M_PI / 2);
      sigma[j] = std::sin(s * theta) / std::sin(theta);
    } else {
      sigma[j] = s;
    }
  }
  sigma.front() = 0.0;
  sigma.back() = 1.0;
  const int r = std::min(order + 1, nz);
  sten.resize(nz);
  for (int j = 0; j < nz; ++j) {
    SigmaStencil& st = sten[j];
    st.start = std::clamp(j - r / 2, 0, nz - r);
    std::vector<double> nodes(sigma.begin() + st.start, sigma.begin() + st.start + r);
    auto c = fornberg_weights(sigma[j], nodes, 2);
    st.d1 = c[1];
    st.d2 = c[2];
  }
  wx1 = centred_weights(a, dx, 1);
  wx2 = centred_weights(a, dx, 2);
}

void SigmaGrid::fill_halo(double* f, int width) const {
  for (int k = 1; k <= a; ++k) {
    const int left = a - k, right = a + nx - 1 + k;       // halo column indices
    int src_l, src_r;                                      // interior columns (with halo offset)
    if (periodic) {
      src_l = a + nx - k;
      src_r = a + k - 1;
    } else {
      src_l = a + k;                  // mirror about the wall node i = 0
      src_r = a + nx - 1 - k;         // mirror about i = nx-1
    }
    std::copy(f + src_l * width, f + (src_l + 1) * width, f + left * width);
    std::copy(f + src_r * width, f + (src_r + 1) * width, f + right * width);
  }
}

void SigmaGrid::ddx(const double* f, double* out, const std::vector<double>& w) const {
  const int n = 2 * a + 1;
  for (int i = 0; i < nx; ++i) {
    double s = 0.0;
    for (int k = 0; k < n; ++k) s += w[k] * f[i + k];
    out[i] = s;
  }
}

}  // namespace hywave::fnpf

#pragma once
// The linear MLS fit of the water's p, u, w, rho at a ghost's interpolation node
// (Colagrossi & Landrini 2003), shared by the walls' ghosts (ghost_boundary.cpp) and the
// structures' (structure.cpp): moments about the node in units of h, solved by Cramer's
// rule. The fit replaces the Shepard value only where the moment matrix is well
// conditioned (det > 0.05 sw^3, sw = sum W V: 0.25 for a full Gaussian neighbourhood, 0.11
// for a node dx/2 from a flat wall) and where it stays within the neighbours' range: near
// splashes and jets the linear fit extrapolates wildly.
#include <algorithm>

namespace hywave::sph {

struct LinearNodeFit {
  double M[3][3] = {{0}}, b[4][3] = {{0}};
  double fmin[4] = {1e300, 1e300, 1e300, 1e300}, fmax[4] = {-1e300, -1e300, -1e300, -1e300};
  // neighbour of weight wv = W V at (qx, qz) = (r_j - r_n) / h with the raw values f
  void add(double wv, double qx, double qz, const double f[4]) {
    const double q[3] = {1.0, qx, qz};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) M[a][c] += wv * q[a] * q[c];
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) b[k][a] += wv * f[k] * q[a];
      fmin[k] = std::min(fmin[k], f[k]);
      fmax[k] = std::max(fmax[k], f[k]);
    }
  }
  // Overwrites *val[k] with the fit's value at the node where the rule above allows it.
  void apply(double sw, double* const val[4]) const {
    const double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                       M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                       M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    if (!(det > 0.05 * sw * sw * sw)) return;
    for (int k = 0; k < 4; ++k) {
      const double* r = b[k];
      const double v = (r[0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                        M[0][1] * (r[1] * M[2][2] - M[1][2] * r[2]) +
                        M[0][2] * (r[1] * M[2][1] - M[1][1] * r[2])) / det;
      if (v >= fmin[k] && v <= fmax[k]) *val[k] = v;
    }
  }
};

}  // namespace hywave::sph

#pragma once
// The GMRES least-squares step by Givens rotations (Saad 2003, §6.5.3), shared by the 2D
// solver (fnpf/gmres.cpp) and the 3D one (fnpf3d/krylov.cpp): H is the (m+1) x m
// Hessenberg matrix, stored by rows; cs, sn the rotations; g the rotated right-hand side.
#include <cmath>
#include <vector>

namespace hywave::fnpf {

// Column k of H just filled by the Arnoldi step: apply the earlier rotations to it, form the
// rotation that zeroes H(k+1, k), apply it to g. Returns |g[k+1]|, the residual's norm.
inline double givens_column(std::vector<std::vector<double>>& H, std::vector<double>& cs,
                            std::vector<double>& sn, std::vector<double>& g, int k) {
  for (int j = 0; j < k; ++j) {
    const double t = cs[j] * H[j][k] + sn[j] * H[j + 1][k];
    H[j + 1][k] = -sn[j] * H[j][k] + cs[j] * H[j + 1][k];
    H[j][k] = t;
  }
  const double den = std::hypot(H[k][k], H[k + 1][k]);
  cs[k] = den > 0 ? H[k][k] / den : 1.0;
  sn[k] = den > 0 ? H[k + 1][k] / den : 0.0;
  H[k][k] = den;
  H[k + 1][k] = 0.0;
  g[k + 1] = -sn[k] * g[k];
  g[k] = cs[k] * g[k];
  return std::abs(g[k + 1]);
}

// y (k values) solving the upper triangular H(0:k, 0:k) y = g(0:k).
inline void back_substitute(const std::vector<std::vector<double>>& H, const std::vector<double>& g, int k,
                            double* y) {
  for (int i = k - 1; i >= 0; --i) {
    double s = g[i];
    for (int j = i + 1; j < k; ++j) s -= H[i][j] * y[j];
    y[i] = s / H[i][i];
  }
}

}  // namespace hywave::fnpf

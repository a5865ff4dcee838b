#include "fnpf/stencils.hpp"

#include <stdexcept>

namespace hywave::fnpf {

std::vector<std::vector<double>> fornberg_weights(double x0, const std::vector<double>& nodes,
                                                  int max_derivative) {
  const int n = static_cast<int>(nodes.size());
  if (n == 0 || max_derivative < 0) throw std::invalid_argument("fornberg_weights: empty stencil");
  const int M = max_derivative;
  std::vector<std::vector<double>> c(M + 1, std::vector<double>(n, 0.0));
  double c1 = 1.0;
  double c4 = nodes[0] - x0;
  c[0][0] = 1.0;
  for (int i = 1; i < n; ++i) {
    const int mn = i < M ? i : M;
    double c2 = 1.0;
    const double c5 = c4;
    c4 = nodes[i] - x0;
    for (int j = 0; j < i; ++j) {
      const double c3 = nodes[i] - nodes[j];
      c2 *= c3;
      if (j == i - 1) {
        for (int k = mn; k >= 1; --k) c[k][i] = c1 * (k * c[k - 1][i - 1] - c5 * c[k][i - 1]) / c2;
        c[0][i] = -c1 * c5 * c[0][i - 1] / c2;
      }
      for (int k = mn; k >= 1; --k) c[k][j] = (c4 * c[k][j] - k * c[k - 1][j]) / c3;
      c[0][j] = c4 * c[0][j] / c3;
    }
    c1 = c2;
  }
  return c;
}

std::vector<double> centred_weights(int a, double dx, int m) {
  std::vector<double> nodes(2 * a + 1);
  for (int k = -a; k <= a; ++k) nodes[k + a] = k * dx;
  return fornberg_weights(0.0, nodes, m)[m];
}

std::vector<double> lagrange_weights(double x0, const std::vector<double>& nodes) {
  return fornberg_weights(x0, nodes, 0)[0];
}

}  // namespace hywave::fnpf

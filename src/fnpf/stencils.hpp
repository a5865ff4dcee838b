#pragma once
// Finite-difference weights of arbitrary order on arbitrary nodes (Fornberg 1988),
// the building block of the flexible-order FNPF discretisation.
#include <vector>

namespace hywave::fnpf {

// Weights c[m][k] such that f^(m)(x0) ~= sum_k c[m][k] f(nodes[k]), m = 0..max_derivative.
// Fornberg, Math. Comp. 51 (1988) 699, algorithm for arbitrarily spaced nodes.
std::vector<std::vector<double>> fornberg_weights(double x0, const std::vector<double>& nodes,
                                                  int max_derivative);

// Centred weights on a uniform grid of spacing dx for derivative m, 2a+1 points,
// offsets -a..a (index k + a).
std::vector<double> centred_weights(int a, double dx, int m);

// Lagrange interpolation weights at x0 over the given nodes (derivative 0).
std::vector<double> lagrange_weights(double x0, const std::vector<double>& nodes);

}  // namespace hywave::fnpf

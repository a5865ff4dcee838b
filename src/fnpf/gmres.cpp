#include "fnpf/gmres.hpp"

#include <cmath>

#include "fnpf/givens.hpp"

namespace hywave::fnpf {

namespace {
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}
}  // namespace

Gmres::Gmres(int n, int restart)
    : n_(n), m_(restart), V_(restart + 1, std::vector<double>(n)), Z_(restart, std::vector<double>(n)),
      H_(restart + 1, std::vector<double>(restart)), cs_(restart), sn_(restart), g_(restart + 1),
      r_(n), w_(n) {}

GmresResult Gmres::solve(const LinearMap& A, const LinearMap& Minv, const std::vector<double>& b,
                         std::vector<double>& x, double tolerance, int max_iterations) {
  GmresResult res;
  const double bnorm = std::sqrt(dot(b, b));
  if (bnorm == 0.0) {
    std::fill(x.begin(), x.end(), 0.0);
    res.converged = true;
    return res;
  }
  while (res.iterations < max_iterations) {
    A(x.data(), r_.data());
    for (int i = 0; i < n_; ++i) r_[i] = b[i] - r_[i];
    double beta = std::sqrt(dot(r_, r_));
    res.relative_residual = beta / bnorm;
    if (res.relative_residual <= tolerance) {
      res.converged = true;
      return res;
    }
    for (int i = 0; i < n_; ++i) V_[0][i] = r_[i] / beta;
    std::fill(g_.begin(), g_.end(), 0.0);
    g_[0] = beta;
    int k = 0;
    for (; k < m_ && res.iterations < max_iterations; ++k) {
      ++res.iterations;
      Minv(V_[k].data(), Z_[k].data());
      A(Z_[k].data(), w_.data());
      for (int j = 0; j <= k; ++j) {  // modified Gram-Schmidt
        const double hjk = dot(w_, V_[j]);
        H_[j][k] = hjk;
        for (int i = 0; i < n_; ++i) w_[i] -= hjk * V_[j][i];
      }
      const double hn = std::sqrt(dot(w_, w_));
      H_[k + 1][k] = hn;
      if (hn > 0.0)
        for (int i = 0; i < n_; ++i) V_[k + 1][i] = w_[i] / hn;
      res.relative_residual = givens_column(H_, cs_, sn_, g_, k) / bnorm;
      if (res.relative_residual <= tolerance || hn == 0.0) {
        ++k;
        break;
      }
    }
    // x += Z y, with H y = g (upper triangular, k x k)
    std::vector<double> y(k);
    back_substitute(H_, g_, k, y.data());
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < n_; ++i) x[i] += y[j] * Z_[j][i];
    if (res.relative_residual <= tolerance) {
      res.converged = true;
      return res;
    }
  }
  return res;
}

}  // namespace hywave::fnpf

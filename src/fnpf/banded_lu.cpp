#include "fnpf/banded_lu.hpp"

#include <algorithm>
#include <cmath>

namespace hywave::fnpf {

bool BandedLU::factorise(const Eigen::SparseMatrix<double>& A, int max_half_bandwidth) {
  n_ = static_cast<int>(A.rows());
  kl_ = ku_ = 0;
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      kl_ = std::max(kl_, r - c);
      ku_ = std::max(ku_, c - r);
    }
  if (kl_ > max_half_bandwidth || ku_ > max_half_bandwidth) return false;
  w_ = kl_ + ku_ + 1;
  band_.assign(static_cast<size_t>(n_) * w_, 0.0);
  std::vector<double> row_norm(n_, 0.0);
  for (int c = 0; c < A.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(A, c); it; ++it) {
      at(static_cast<int>(it.row()), c) += it.value();
      row_norm[it.row()] = std::max(row_norm[it.row()], std::abs(it.value()));
    }
  inv_diag_.assign(n_, 0.0);
  for (int k = 0; k < n_; ++k) {
    const double p = at(k, k);
    if (!(std::abs(p) > 1e-10 * row_norm[k])) return false;  // would need pivoting
    inv_diag_[k] = 1.0 / p;
    const int iend = std::min(k + kl_, n_ - 1), jend = std::min(k + ku_, n_ - 1);
    for (int i = k + 1; i <= iend; ++i) {
      double& lik = at(i, k);
      if (lik == 0.0) continue;
      lik *= inv_diag_[k];
      for (int j = k + 1; j <= jend; ++j) at(i, j) -= lik * at(k, j);
    }
  }
  return true;
}

void BandedLU::solve(const double* b, double* x) const {
  // forward: L y = b (unit lower), stored in x
  for (int i = 0; i < n_; ++i) {
    const int j0 = std::max(0, i - kl_);
    const double* row = band_.data() + static_cast<size_t>(i) * w_ + (j0 - i + kl_);
    // short dot products: let the compiler split the sum (latency, not flops, bounds it)
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (int j = j0; j < i; ++j) s += row[j - j0] * x[j];
    x[i] = b[i] - s;
  }
  // backward: U x = y
  for (int i = n_ - 1; i >= 0; --i) {
    const int j1 = std::min(n_ - 1, i + ku_);
    const double* row = band_.data() + static_cast<size_t>(i) * w_ + kl_;  // diagonal
    double s = 0.0;
#pragma omp simd reduction(+ : s)
    for (int j = i + 1; j <= j1; ++j) s += row[j - i] * x[j];
    x[i] = (x[i] - s) * inv_diag_[i];
  }
}

}  // namespace hywave::fnpf

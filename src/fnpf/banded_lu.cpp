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
  lcol_.assign(static_cast<size_t>(n_) * kl_, 0.0);
  ucol_.assign(static_cast<size_t>(n_) * ku_, 0.0);
  for (int j = 0; j < n_; ++j) {
    for (int k = 0; k < kl_ && j + 1 + k < n_; ++k) lcol_[static_cast<size_t>(j) * kl_ + k] = at(j + 1 + k, j);
    for (int k = 0; k < ku_ && j - 1 - k >= 0; ++k) ucol_[static_cast<size_t>(j) * ku_ + k] = at(j - 1 - k, j);
  }
  return true;
}

// Scalar on purpose: vector stores into x overlap the next column's loads and stall store
// forwarding, which made the vectorised axpy form about 2x slower (perf annotate).
__attribute__((optimize("no-tree-vectorize"))) void BandedLU::solve(const double* b,
                                                                     double* x) const {
  std::copy(b, b + n_, x);
  // forward: L y = b (unit lower), by columns
  for (int j = 0; j < n_; ++j) {
    const double xj = x[j];
    const int m = std::min(kl_, n_ - 1 - j);
    const double* l = lcol_.data() + static_cast<size_t>(j) * kl_;
    double* xs = x + j + 1;
    for (int k = 0; k < m; ++k) xs[k] -= l[k] * xj;
  }
  // backward: U x = y, by columns
  for (int j = n_ - 1; j >= 0; --j) {
    x[j] *= inv_diag_[j];
    const double xj = x[j];
    const int m = std::min(ku_, j);
    const double* u = ucol_.data() + static_cast<size_t>(j) * ku_;
    for (int k = 0; k < m; ++k) x[j - 1 - k] -= u[k] * xj;
  }
}

}  // namespace hywave::fnpf

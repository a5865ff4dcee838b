#pragma once
// LU factorisation without pivoting of a banded matrix (Golub & Van Loan, Alg. 4.3.1).
// With unknowns ordered sigma-fastest, the second-order preconditioner of a walled FNPF
// domain has half-bandwidth nz, so its LU is fill-free beyond the band and a solve costs
// (kl + ku) multiply-adds per unknown; Eigen's supernodal SparseLU on the same matrix was
// about 2.5x slower per solve (docs/performance.md). Without pivoting the factorisation is
// only safe for well-conditioned pivots: factorise() reports failure so that the caller
// can fall back to a pivoting sparse LU.
#include <Eigen/SparseCore>
#include <vector>

namespace hywave::fnpf {

class BandedLU {
 public:
  // False if the matrix is not within a band that pays off, or a pivot is too small.
  bool factorise(const Eigen::SparseMatrix<double>& A, int max_half_bandwidth);
  // x = A^-1 b (in and out may not alias).
  void solve(const double* b, double* x) const;
  int lower() const { return kl_; }
  int upper() const { return ku_; }

 private:
  double& at(int i, int j) { return band_[static_cast<size_t>(i) * w_ + (j - i + kl_)]; }
  double at(int i, int j) const { return band_[static_cast<size_t>(i) * w_ + (j - i + kl_)]; }
  int n_ = 0, kl_ = 0, ku_ = 0, w_ = 0;
  std::vector<double> band_, inv_diag_;
  // The factors stored by column for the solves: column-oriented (axpy) substitution
  // leaves one multiply-add of latency between consecutive unknowns instead of a whole
  // dot product, which is what bounds a banded solve.
  std::vector<double> lcol_;  // lcol_[j*kl + k] = L(j+1+k, j)
  std::vector<double> ucol_;  // ucol_[j*ku + k] = U(j-1-k, j)
};

}  // namespace hywave::fnpf

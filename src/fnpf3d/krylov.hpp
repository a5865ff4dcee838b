#pragma once
// Restarted GMRES(m), right-preconditioned with the preconditioned basis kept (the form of
// fnpf/gmres.hpp, Saad 2003 Alg. 9.5 and 9.6), with its vector operations spread over the
// OpenMP threads. Every inner product is summed in blocks of a fixed length, the block sums
// added in block order, so that the iterates do not depend on the thread count (bit for
// bit). Modified Gram-Schmidt fuses each projection's update with the next inner product:
//   w <- w - h_j v_j, h_{j+1} = (w, v_{j+1}) in one pass over w.
#include <vector>

#include "fnpf/gmres.hpp"

namespace hywave::fnpf3d {

// Fixed-order parallel reductions over vectors of length n.
class BlockSums {
 public:
  explicit BlockSums(std::size_t n);
  double dot(const double* a, const double* b);
  // w <- w - h v, then returns (w, u) (u null: (w, w))
  double axpy_dot(double* w, double h, const double* v, const double* u);

 private:
  double total() const;  // the block sums in block order
  std::size_t n_, blocks_;
  std::vector<double> part_;
};

class ParallelGmres {
 public:
  ParallelGmres(int n, int restart);
  // x holds the initial guess on entry and the solution on exit.
  fnpf::GmresResult solve(const fnpf::LinearMap& A, const fnpf::LinearMap& Minv, const std::vector<double>& b,
                          std::vector<double>& x, double tolerance, int max_iterations);

 private:
  // one Arnoldi step: w = A M^-1 v_k orthogonalised against v_0..v_k into H(:, k), v_{k+1}
  double arnoldi(const fnpf::LinearMap& A, const fnpf::LinearMap& Minv, int k);
  void update(std::vector<double>& x, int k);  // x += Z y, H y = g

  int n_, m_;
  BlockSums sums_;
  std::vector<std::vector<double>> V_, Z_, H_;
  std::vector<double> cs_, sn_, g_, r_, w_, y_;
};

}  // namespace hywave::fnpf3d

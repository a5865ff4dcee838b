#pragma once
// Restarted GMRES(m), right-preconditioned (Saad & Schultz 1986; Saad 2003 Alg. 9.5):
// solves A x = b with A M^-1 y = b, x = M^-1 y, so the residual it monitors is the
// true residual of the unpreconditioned system.
#include <functional>
#include <vector>

namespace hywave::fnpf {

struct GmresResult {
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = false;
};

using LinearMap = std::function<void(const double* in, double* out)>;

class Gmres {
 public:
  Gmres(int n, int restart);
  // x holds the initial guess on entry and the solution on exit.
  GmresResult solve(const LinearMap& A, const LinearMap& Minv, const std::vector<double>& b,
                    std::vector<double>& x, double tolerance, int max_iterations);

 private:
  int n_, m_;
  std::vector<std::vector<double>> V_;      // Krylov basis, m+1 vectors
  std::vector<std::vector<double>> Z_;      // preconditioned basis M^-1 v_k (flexible form)
  std::vector<std::vector<double>> H_;      // Hessenberg (m+1) x m
  std::vector<double> cs_, sn_, g_, r_, w_;
};

}  // namespace hywave::fnpf

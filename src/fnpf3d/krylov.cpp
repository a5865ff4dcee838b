#include "fnpf3d/krylov.hpp"

#include <algorithm>
#include <cmath>

#include "fnpf/givens.hpp"

namespace hywave::fnpf3d {

namespace {
constexpr std::size_t kBlock = 4096;  // the reduction block: the sums' order is fixed by it
constexpr int kLanes = 8;             // independent partial sums within a block (SIMD lanes)

// sum over [i0, i1) of a_i b_i, lane l taking i = i0 + l (mod 8), the lanes added in order
inline double block_dot(const double* __restrict a, const double* __restrict b, std::size_t i0, std::size_t i1) {
  double s[kLanes] = {};
  std::size_t i = i0;
  for (; i + kLanes <= i1; i += kLanes)
    for (int l = 0; l < kLanes; ++l) s[l] += a[i + l] * b[i + l];
  for (int l = 0; i < i1; ++i, ++l) s[l] += a[i] * b[i];
  double t = 0.0;
  for (int l = 0; l < kLanes; ++l) t += s[l];
  return t;
}
// a small vector is not worth the threads' start
constexpr std::size_t kParallelMin = 1 << 14;
}  // namespace

BlockSums::BlockSums(std::size_t n) : n_(n), blocks_((n + kBlock - 1) / kBlock), part_(blocks_, 0.0) {}

double BlockSums::total() const {
  double t = 0.0;
  for (double p : part_) t += p;
  return t;
}

double BlockSums::dot(const double* a, const double* b) {
  const long nb = static_cast<long>(blocks_);
#pragma omp parallel for schedule(static) if (n_ >= kParallelMin)
  for (long q = 0; q < nb; ++q) part_[q] = block_dot(a, b, q * kBlock, std::min(n_, (q + 1) * kBlock));
  return total();
}

double BlockSums::axpy_dot(double* __restrict w, double h, const double* __restrict v, const double* u) {
  const long nb = static_cast<long>(blocks_);
#pragma omp parallel for schedule(static) if (n_ >= kParallelMin)
  for (long q = 0; q < nb; ++q) {
    const std::size_t i0 = q * kBlock, i1 = std::min(n_, (q + 1) * kBlock);
    for (std::size_t i = i0; i < i1; ++i) w[i] -= h * v[i];
    part_[q] = block_dot(w, u ? u : w, i0, i1);
  }
  return total();
}

ParallelGmres::ParallelGmres(int n, int restart)
    : n_(n), m_(restart), sums_(n), V_(restart + 1, std::vector<double>(n)), Z_(restart, std::vector<double>(n)),
      H_(restart + 1, std::vector<double>(restart)), cs_(restart), sn_(restart), g_(restart + 1),
      r_(n), w_(n), y_(restart) {}

double ParallelGmres::arnoldi(const fnpf::LinearMap& A, const fnpf::LinearMap& Minv, int k) {
  Minv(V_[k].data(), Z_[k].data());
  A(Z_[k].data(), w_.data());
  double h = sums_.dot(w_.data(), V_[0].data());
  for (int j = 0; j <= k; ++j) {  // modified Gram-Schmidt, each update fused with the next product
    H_[j][k] = h;
    h = sums_.axpy_dot(w_.data(), h, V_[j].data(), j < k ? V_[j + 1].data() : nullptr);
  }
  const double hn = std::sqrt(h);
  H_[k + 1][k] = hn;
  if (hn > 0.0) {
    double* vk = V_[k + 1].data();
    const double* w = w_.data();
#pragma omp parallel for schedule(static) if (n_ >= static_cast<int>(kParallelMin))
    for (int i = 0; i < n_; ++i) vk[i] = w[i] / hn;
  }
  return hn;
}

void ParallelGmres::update(std::vector<double>& x, int k) {
  fnpf::back_substitute(H_, g_, k, y_.data());
  double* xp = x.data();
#pragma omp parallel for schedule(static) if (n_ >= static_cast<int>(kParallelMin))
  for (int i = 0; i < n_; ++i) {
    double s = xp[i];
    for (int j = 0; j < k; ++j) s += y_[j] * Z_[j][i];
    xp[i] = s;
  }
}

fnpf::GmresResult ParallelGmres::solve(const fnpf::LinearMap& A, const fnpf::LinearMap& Minv,
                                       const std::vector<double>& b, std::vector<double>& x, double tolerance,
                                       int max_iterations) {
  fnpf::GmresResult res;
  const double bnorm = std::sqrt(sums_.dot(b.data(), b.data()));
  if (bnorm == 0.0) {
    std::fill(x.begin(), x.end(), 0.0);
    res.converged = true;
    return res;
  }
  while (res.iterations < max_iterations) {
    A(x.data(), r_.data());
    double* r = r_.data();
    const double* bp = b.data();
#pragma omp parallel for schedule(static) if (n_ >= static_cast<int>(kParallelMin))
    for (int i = 0; i < n_; ++i) r[i] = bp[i] - r[i];
    const double beta = std::sqrt(sums_.dot(r, r));
    res.relative_residual = beta / bnorm;
    if (res.relative_residual <= tolerance) return res.converged = true, res;
    double* v0 = V_[0].data();
#pragma omp parallel for schedule(static) if (n_ >= static_cast<int>(kParallelMin))
    for (int i = 0; i < n_; ++i) v0[i] = r[i] / beta;
    std::fill(g_.begin(), g_.end(), 0.0);
    g_[0] = beta;
    int k = 0;
    for (; k < m_ && res.iterations < max_iterations; ++k) {
      ++res.iterations;
      const double hn = arnoldi(A, Minv, k);
      res.relative_residual = fnpf::givens_column(H_, cs_, sn_, g_, k) / bnorm;
      if (res.relative_residual <= tolerance || hn == 0.0) {
        ++k;
        break;
      }
    }
    update(x, k);
    if (res.relative_residual <= tolerance) return res.converged = true, res;
  }
  return res;
}

}  // namespace hywave::fnpf3d

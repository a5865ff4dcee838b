#pragma once
// Smoothing kernels in 2D, evaluated from r^2 (no sqrt in the hot loop where avoidable).
//   gaussian:    renormalised Gaussian (Colagrossi & Landrini 2003), support 3h,
//                W = [exp(-q^2) - exp(-9)] / [pi h^2 (1 - 10 exp(-9))], q = r/h <= 3
//   wendland_c2: Wendland C2, support 2h, W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1)
// grad_i W_ij = F(r) (r_i - r_j) with F = W'(r)/r <= 0.
#include <cmath>
#include <string>

#include "sph/exp_neg.hpp"

namespace hywave::sph {

enum class KernelType { gaussian, wendland_c2 };

class Kernel {
 public:
  Kernel(KernelType type, double h);
  KernelType type() const { return type_; }
  double h() const { return h_; }
  double support() const { return support_; }   // radius beyond which W = 0
  double support2() const { return support2_; }
  double W(double r2) const;                     // kernel value at |r|^2 = r2
  double F(double r2) const;                     // W'(r)/r at |r|^2 = r2
  // The same functions with the kernel type fixed at compile time (hot loops hoist the
  // switch out of the pair loop). Bitwise identical to W / F.
  template <KernelType T> double W_of(double r2) const;
  template <KernelType T> double F_of(double r2) const;
  static const char* name(KernelType t);

 private:
  KernelType type_;
  double h_, support_, support2_, norm_, inv_h2_;
  double fnorm_;   // F = fnorm_ * (shape factor), see kernel.cpp
  double shift_;   // Gaussian: exp(-9), the value subtracted at the support
};

// Branch-free (the value is computed, then selected inside the support) so that the pair
// loops that call these vectorise; r2 >= 0, so sqrt and exp_neg are defined either way.
template <KernelType T>
inline double Kernel::W_of(double r2) const {
  double v;
  if constexpr (T == KernelType::gaussian) {
    v = norm_ * (exp_neg(r2 * inv_h2_) - shift_);
  } else {
    const double q = std::sqrt(r2 * inv_h2_), a = 1.0 - 0.5 * q, a2 = a * a;
    v = norm_ * a2 * a2 * (2.0 * q + 1.0);
  }
  return r2 < support2_ ? v : 0.0;
}

template <KernelType T>
inline double Kernel::F_of(double r2) const {
  double v;
  if constexpr (T == KernelType::gaussian) {
    v = fnorm_ * exp_neg(r2 * inv_h2_);
  } else {
    const double q = std::sqrt(r2 * inv_h2_), a = 1.0 - 0.5 * q;
    v = fnorm_ * a * a * a;
  }
  return r2 < support2_ ? v : 0.0;
}

inline double Kernel::W(double r2) const {
  return type_ == KernelType::gaussian ? W_of<KernelType::gaussian>(r2)
                                       : W_of<KernelType::wendland_c2>(r2);
}
inline double Kernel::F(double r2) const {
  return type_ == KernelType::gaussian ? F_of<KernelType::gaussian>(r2)
                                       : F_of<KernelType::wendland_c2>(r2);
}

}  // namespace hywave::sph

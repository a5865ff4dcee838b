#pragma once
// Smoothing kernels in 2D, evaluated from r^2 (no sqrt in the hot loop where avoidable).
//   gaussian:    renormalised Gaussian (Colagrossi & Landrini 2003), support 3h,
//                W = [exp(-q^2) - exp(-9)] / [pi h^2 (1 - 10 exp(-9))], q = r/h <= 3
//   wendland_c2: Wendland C2, support 2h, W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1)
// grad_i W_ij = F(r) (r_i - r_j) with F = W'(r)/r <= 0.
#include <string>

namespace hywave::sph {

enum class KernelType { gaussian, wendland_c2 };

class Kernel {
 public:
  Kernel(KernelType type, double h);
  KernelType type() const { return type_; }
  double h() const { return h_; }
  double support() const { return support_; }   // radius beyond which W = 0
  double W(double r2) const;                     // kernel value at |r|^2 = r2
  double F(double r2) const;                     // W'(r)/r at |r|^2 = r2
  static KernelType parse(const std::string& name);  // "gaussian" | "wendland_c2"

 private:
  KernelType type_;
  double h_, support_, support2_, norm_, inv_h2_;
};

}  // namespace hywave::sph

#include "sph/kernel.hpp"

#include <cmath>
#include <stdexcept>

namespace hywave::sph {

// Normalisation in 2D: integral of W over the disc of the support = 1.
//  Gaussian, q = r/h <= 3: int_0^3 (exp(-q^2) - e^-9) 2 pi q dq h^2 = pi h^2 (1 - 10 e^-9)
//    dW/dr = -2 r/h^2 norm exp(-q^2)  =>  F = -2 norm/h^2 exp(-q^2)
//  Wendland C2, q <= 2: int_0^2 (1 - q/2)^4 (2q + 1) 2 pi q dq = 4 pi / 7  =>  7/(4 pi h^2)
//    dW/dq = -5 q (1 - q/2)^3 norm  =>  F = (dW/dq)/(h r) = -5 norm/h^2 (1 - q/2)^3
Kernel::Kernel(KernelType type, double h) : type_(type), h_(h) {
  if (!(h > 0.0)) throw std::invalid_argument("Kernel: h must be > 0");
  inv_h2_ = 1.0 / (h * h);
  if (type == KernelType::gaussian) {
    shift_ = std::exp(-9.0);
    support_ = 3.0 * h;
    norm_ = 1.0 / (M_PI * h * h * (1.0 - 10.0 * shift_));
    fnorm_ = -2.0 * norm_ * inv_h2_;
  } else {
    shift_ = 0.0;
    support_ = 2.0 * h;
    norm_ = 7.0 / (4.0 * M_PI * h * h);
    fnorm_ = -5.0 * norm_ * inv_h2_;
  }
  support2_ = support_ * support_;
}

const char* Kernel::name(KernelType t) {
  return t == KernelType::gaussian ? "gaussian" : "wendland_c2";
}

}  // namespace hywave::sph

#include "sph/wave_maker.hpp"

#include <cmath>

#include "waves/wave_theory.hpp"

namespace hywave::sph {

PistonWaveMaker::PistonWaveMaker(double height, double period, double depth, double g, int order,
                                 double ramp_time)
    : omega_(2 * M_PI / period), ramp_(ramp_time) {
  const double k = waves::wavenumber(omega_, depth, g), kh = k * depth;
  const double m1 = 2.0 * (std::cosh(2 * kh) - 1.0) / (std::sinh(2 * kh) + 2 * kh);  // H/S
  stroke_ = height / m1;
  const double s = std::sinh(kh);
  a2_ = order >= 2 ? height * height / (32.0 * depth) * (3.0 * std::cosh(kh) / (s * s * s) - 2.0 / m1)
                   : 0.0;
}

void PistonWaveMaker::motion(double t, double& X, double& U, double& A) const {
  const double w = omega_;
  // paddle motion without ramp and its derivatives
  const double x = 0.5 * stroke_ * std::sin(w * t) + a2_ * std::sin(2 * w * t);
  const double v = 0.5 * stroke_ * w * std::cos(w * t) + 2 * w * a2_ * std::cos(2 * w * t);
  const double acc = -0.5 * stroke_ * w * w * std::sin(w * t) - 4 * w * w * a2_ * std::sin(2 * w * t);
  double r = 1.0, dr = 0.0, ddr = 0.0;
  if (t <= 0.0) {
    r = 0.0;
  } else if (ramp_ > 0.0 && t < ramp_) {
    const double c = M_PI / ramp_;
    r = 0.5 * (1.0 - std::cos(c * t));
    dr = 0.5 * c * std::sin(c * t);
    ddr = 0.5 * c * c * std::cos(c * t);
  }
  X = r * x;
  U = dr * x + r * v;
  A = ddr * x + 2 * dr * v + r * acc;
}

double PistonWaveMaker::displacement(double t) const {
  double X, U, A;
  motion(t, X, U, A);
  return X;
}
double PistonWaveMaker::velocity(double t) const {
  double X, U, A;
  motion(t, X, U, A);
  return U;
}
double PistonWaveMaker::acceleration(double t) const {
  double X, U, A;
  motion(t, X, U, A);
  return A;
}

}  // namespace hywave::sph

#pragma once
// Linear (Airy) regular wave, first-order Stokes theory.
#include "waves/wave_theory.hpp"

namespace hywave::waves {

class LinearWave : public WaveTheory {
 public:
  // height H, period T, depth d, gravity g, phase reference x_ref (crest at x_ref, t = 0).
  LinearWave(double height, double period, double depth, double g, double x_ref);

  std::string name() const override { return "linear"; }
  double eta(double x, double t) const override;
  Velocity velocity(double x, double z, double t) const override;
  double potential(double x, double z, double t) const override;
  double period() const override { return period_; }
  double wavelength() const override;  // linear wavelength 2 pi / k
  double height() const override { return height_; }
  double depth() const override { return depth_; }

  double wavenumber() const { return k_; }
  double omega() const { return omega_; }
  // d/dt of the uniform part of the potential, -(H^2 omega^2 / 16) / sinh^2(k d) [m^2/s^2]
  // (see linear_wave.cpp).
  double drift_rate() const { return drift_rate_; }

 private:
  double phase(double x, double t) const { return k_ * (x - x_ref_) - omega_ * t; }

  double height_, period_, depth_, g_, x_ref_;
  double omega_, k_, drift_rate_;
};

}  // namespace hywave::waves

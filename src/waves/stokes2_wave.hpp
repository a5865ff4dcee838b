#pragma once
// Second-order Stokes regular wave (Dean & Dalrymple 1991, sec. 11.2).
#include "waves/linear_wave.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::waves {

class Stokes2Wave : public WaveTheory {
 public:
  Stokes2Wave(double height, double period, double depth, double g, double x_ref);

  std::string name() const override { return "stokes2"; }
  double eta(double x, double t) const override;
  Velocity velocity(double x, double z, double t) const override;
  double potential(double x, double z, double t) const override;
  double period() const override { return first_.period(); }
  double wavelength() const override { return first_.wavelength(); }  // linear (unchanged at 2nd order)
  double height() const override { return first_.height(); }
  double depth() const override { return first_.depth(); }

  double wavenumber() const { return first_.wavenumber(); }
  // Amplitude of the cos(2 theta) term of eta [m].
  double second_harmonic_amplitude() const { return eta2_; }
  // Same uniform drift rate as LinearWave::drift_rate(), -(H^2 omega^2/16)/sinh^2(kd).
  double drift_rate() const { return first_.drift_rate(); }

 private:
  LinearWave first_;  // first-order part, including the uniform drift term
  double x_ref_;
  double eta2_;       // (H^2 k / 16) cosh(kd) (2 + cosh 2kd) / sinh^3(kd)
  double phi2_;       // (3/32) H^2 omega cosh(2kd) / sinh^4(kd), multiplies cosh(2k(z+d))/cosh(2kd)
};

}  // namespace hywave::waves

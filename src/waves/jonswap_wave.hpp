#pragma once
// Irregular long-crested sea: linear superposition of JONSWAP components
// (Hasselmann et al. 1973, Dtsch. Hydrogr. Z. A8(12)).
#include <vector>

#include "waves/wave_theory.hpp"

namespace hywave::waves {

struct JonswapParams {
  double hs = 0.0;     // significant wave height Hs = 4 sqrt(m0) [m]
  double tp = 0.0;     // peak period [s]
  double gamma = 3.3;  // peak enhancement factor
  unsigned long long seed = 1;
  int components = 256;
  double f_min_factor = 0.5, f_max_factor = 3.0;  // band [f_min, f_max] / (1/tp)
  double x_ref = 0.0;
};

struct WaveComponent {
  double frequency;  // f_n [Hz]
  double omega;      // 2 pi f_n [rad/s]
  double k;          // from the linear dispersion relation [rad/m]
  double amplitude;  // a_n = sqrt(2 S(f_n) df) [m]
  double phase;      // epsilon_n in [0, 2 pi)
};

class JonswapWave : public WaveTheory {
 public:
  JonswapWave(const JonswapParams& p, double depth, double g);

  std::string name() const override { return "jonswap"; }
  double eta(double x, double t) const override;
  // Above still water (z > 0) the fields are linearly extrapolated from z = 0 (see .cpp).
  Velocity velocity(double x, double z, double t) const override;
  double potential(double x, double z, double t) const override;
  double period() const override { return tp_; }
  double wavelength() const override { return wavelength_; }  // linear wavelength at tp
  double height() const override { return hs_; }
  double depth() const override { return depth_; }

  // eta = sum_n a_n cos(k_n (x - x_ref) - omega_n t + phase_n)
  const std::vector<WaveComponent>& components() const { return comp_; }
  double frequency_step() const { return df_; }
  // Uniform drift rate of the potential, sum_n -(a_n^2 omega_n^2 / 4) / sinh^2(k_n d).
  double drift_rate() const { return drift_rate_; }

 private:
  std::vector<WaveComponent> comp_;
  std::vector<double> tanh_kd_;  // tanh(k_n d)
  double hs_, tp_, depth_, g_, x_ref_, df_, wavelength_, drift_rate_ = 0.0;
};

}  // namespace hywave::waves

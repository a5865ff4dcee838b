#pragma once
// Steady nonlinear regular wave by the Fourier stream-function method
// (Rienecker & Fenton 1981, J. Fluid Mech. 104:119; Fenton 1988, Computers & Geosciences 14:357).
#include <vector>

#include "waves/wave_theory.hpp"

namespace hywave::waves {

class StreamFunctionWave : public WaveTheory {
 public:
  // height H, period T, mean depth d, gravity g, crest at x_ref when t = 0, Fourier order N,
  // mean Eulerian current c_E (0: Stokes' first definition of the wave speed, c = ubar).
  // Throws ParameterError("height", ...) if H >= breaking_height(T, d, g) or Newton fails.
  StreamFunctionWave(double height, double period, double depth, double g, double x_ref,
                     int order = 20, double eulerian_current = 0.0);

  std::string name() const override { return "stream_function"; }
  double eta(double x, double t) const override;
  Velocity velocity(double x, double z, double t) const override;
  double potential(double x, double z, double t) const override;
  double period() const override { return period_; }
  double wavelength() const override;  // nonlinear wavelength 2 pi / k of the solution
  double height() const override { return height_; }
  double depth() const override { return depth_; }

  // Solution, dimensional (SI). Frame moving with the wave: X = x - x_ref - c t, Y = z + d,
  //   psi(X, Y) = -ubar Y + sum_j B_j sinh(j k Y) / cosh(j k d) cos(j k X).
  int order() const { return static_cast<int>(b_.size()); }
  double wavenumber() const { return k_; }
  double phase_speed() const { return c_; }           // c = L / T
  double mean_fluid_speed() const { return ubar_; }   // ubar, mean speed in the wave frame
  double eulerian_current() const { return c_ - ubar_; }
  double volume_flux() const { return q_; }           // Q, under the wave in its frame [m^2/s]
  double bernoulli_constant() const { return r_; }    // R = (U^2+V^2)/2 + g Y at the surface [m^2/s^2]
  const std::vector<double>& coefficients() const { return b_; }  // B_1..B_N [m^2/s]
  // Y-values of the surface (height above the bed) at X_m = m L / (2N), m = 0..N (crest..trough).
  const std::vector<double>& collocation_elevations() const { return eta_m_; }
  // Largest |residual| of the collocation equations at the converged solution, made
  // dimensionless with d and g (the solver converges to <= 1e-10).
  double newton_residual() const { return newton_residual_; }
  // d/dt of the uniform part of the potential: c^2/2 + g d - R (see stream_function_wave.cpp).
  double drift_rate() const { return drift_rate_; }

 private:
  struct Sums {
    double psi, phi, u, w;  // sum_j of B_j S_j cos, B_j C_j sin, jk B_j C_j cos, jk B_j S_j sin
  };
  Sums sums(double X, double Y) const;
  double surface_y(double X) const;  // Y of the free surface (streamline psi = -Q)
  void surface_coefficients(const std::vector<double>& cos_t);  // e_ from eta_m_ (DCT-I)
  void check_no_stagnation(const std::string& what) const;  // throws where the crest is too fast

  double height_, period_, depth_, g_, x_ref_;
  double k_ = 0.0, c_ = 0.0, ubar_ = 0.0, q_ = 0.0, r_ = 0.0, drift_rate_ = 0.0;
  std::vector<double> b_;          // B_j, j = 1..N (index j-1)
  std::vector<double> eta_m_;      // surface Y at the collocation points
  std::vector<double> e_;          // cosine coefficients of eta - d, j = 0..N (first guess of eta)
  std::vector<double> inv_1p_r_;   // 1 / (1 + exp(-2 j k d)), j = 1..N
  double newton_residual_ = 0.0;
};

}  // namespace hywave::waves

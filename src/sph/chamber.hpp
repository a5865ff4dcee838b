#pragma once
// Pneumatic chambers (an oscillating water column's air): the SPH is single-phase, so the
// air acts through one uniform pressure p_c(t) on the water under the chamber, which the
// momentum equation applies where the free surface cuts the kernel (RhsParams::p_air).
//
// Per chamber [x_min, x_max] below its ceiling, after every SPH step of dt:
//   level  eta_c: the mean of the SPH surface (Flume::eta_at) at `samples` points across
//          the chamber;
//   flux   q = -dV_air/dt = b d eta_c/dt per metre width (b = x_max - x_min; the level's
//          change over the step, low-passed over `filter_time`: the surface reading moves
//          with single particles), positive when the water rises and air leaves;
//   p_c    from the power take-off (PTO):
//            constant  P r(t), r the half-cosine ramp over ramp_time (verification)
//            linear    K q
//            quadratic rho_air / (2 C_d^2 eps^2) |q| q / b^2 (the orifice; docs/theory.md)
//            open      0
//   power  p_c q.
#include <functional>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "sph/particles.hpp"

namespace hywave::sph {

struct ChamberConfig {
  std::string name;
  double x_min = 0.0, x_max = 1.0;  // the chamber's walls [m]
  double ceiling = 1.0;             // its roof [m]
  enum class Pto { constant, linear, quadratic, open };
  Pto pto = Pto::open;
  double pressure = 0.0, ramp_time = 0.0;  // constant [Pa], [s]
  double coefficient = 0.0;                // linear: K [Pa s/m^2 per metre width]
  double opening_ratio = 0.01, discharge_coefficient = 0.6;  // quadratic: eps, C_d
  double rho_air = 1.225;                  // [kg/m^3]
  int samples = 5;                         // surface readings across the chamber
  double filter_time = 0.05;               // the flux's low-pass [s]
};

struct ChamberState {
  double level = 0.0, flux = 0.0, pressure = 0.0;
  double power() const { return pressure * flux; }
};

class Chambers {
 public:
  explicit Chambers(std::vector<ChamberConfig> chambers);
  const std::vector<ChamberConfig>& configs() const { return cfg_; }
  const std::vector<ChamberState>& states() const { return state_; }
  // The air's pressure per particle: p_c on the water inside a chamber, 0 elsewhere.
  void assign(const Particles& P, std::vector<double>& p_air) const;
  // The air's pressure at (x, z): p_c in a chamber below its ceiling, else 0 (what a dry
  // ghost carries, taken at its node, which lies in the air: the walls' and the structures')
  double pressure_at(double x, double z) const {
    for (std::size_t k = 0; k < cfg_.size(); ++k)
      if (x > cfg_[k].x_min && x < cfg_[k].x_max && z < cfg_[k].ceiling) return state_[k].pressure;
    return 0.0;
  }
  // After a step of dt ending at t: level, flux and the pressure for the next step.
  // eta(x): the SPH surface (NaN where dry). start(): the first reading, at t.
  void update(const std::function<double(double)>& eta, double t, double dt);
  void start(const std::function<double(double)>& eta, double t);
  void serialize(Archive& a);

 private:
  double level(std::size_t k, const std::function<double(double)>& eta) const;
  double pto_pressure(std::size_t k, double t) const;
  std::vector<ChamberConfig> cfg_;
  std::vector<ChamberState> state_;
};

}  // namespace hywave::sph

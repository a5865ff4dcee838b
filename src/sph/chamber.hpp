#pragma once
// Pneumatic chambers (an oscillating water column's air): the SPH is single-phase, so the
// air acts through one uniform pressure p_c(t) on the water under the chamber, applied as
// the traction -p_c n dS of the free surface spread over the surface layer (assign;
// RhsParams::a_air_x/z; docs/theory.md, "Pneumatic chambers"):
//   a_i = C p_c Wbar(eta(x_i) - z_i) (eta'(x_i), -1) / rho_i,
// Wbar the kernel's marginal (the kernel integrated along a line), eta the SPH surface read
// at the midpoints of parts of width <= h across the chamber (linear between them), and C
// one constant per chamber and step, b / sum_i V_i Wbar_i, so that the water's load is
// exactly p_c b downwards (b = x_max - x_min). The load is the gradient of p_c G(eta - z),
// G the kernel's smoothed step across the surface: it drives no vorticity, and the water
// below the layer stands at p_c plus its hydrostatic pressure.
//
// Per chamber [x_min, x_max] below its ceiling, after every SPH step of dt:
//   level  eta_c: the mean of the SPH surface (Flume::eta_at) at `samples` points across
//          the chamber;
//   flux   q = -dV_air/dt = b d eta_c/dt per metre width (b = x_max - x_min; the level's
//          change over the step, low-passed over `filter_time`: the surface reading moves
//          with single particles), positive when the water rises and air leaves;
//   p_c    from the power take-off (PTO):
//            constant  P r(t), r the half-cosine ramp over ramp_time (waves/ramp.hpp; verification)
//            linear    K q
//            quadratic rho_air / (2 C_d^2 eps^2) |q| q / b^2 (the orifice; docs/theory.md)
//            open      0
//   power  p_c q_pto, q_pto the volume flux through the PTO (q with incompressible air);
//   flux_w b times the mean vertical velocity of the surface (Flume::surface_feedback's
//          w~ at the same points, low-passed alike): the same flux read from the surface
//          particles' motion, a check on q (docs/validation/sph_chamber.md).
// Compressible air (linear and quadratic PTOs; docs/theory.md): the chamber's air, of
// volume V = b (ceiling - eta_c) per metre width, compresses adiabatically,
//   dp_c/dt = gamma (p_atm + p_c) / V (q - q_pto(p_c)),
// q_pto the PTO's law solved for the flux (linear p_c / K; the orifice's
// sign(p_c) C_d eps b sqrt(2 |p_c| / rho_air)), advanced per step by backward Euler in q_pto.
#include <functional>
#include <string>
#include <vector>

#include "core/archive.hpp"
#include "sph/kernel.hpp"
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
  bool compressible = false;               // adiabatic air (linear, quadratic)
  double p_atm = 101325.0, gamma = 1.4;    // [Pa], the ratio of specific heats
  int samples = 5;                         // surface readings across the chamber
  double filter_time = 0.05;               // the flux's low-pass [s]
};

struct ChamberState {
  double level = 0.0, flux = 0.0, pressure = 0.0;
  double pto_flux = 0.0;  // through the PTO (the flux, with incompressible air)
  double flux_w = 0.0;    // from the surface's vertical velocity (a check on flux)
  double power() const { return pressure * pto_flux; }
};

class Chambers {
 public:
  // K: the SPH's kernel (its marginal shapes the load across the surface layer)
  Chambers(std::vector<ChamberConfig> chambers, const Kernel& K);
  const std::vector<ChamberConfig>& configs() const { return cfg_; }
  const std::vector<ChamberState>& states() const { return state_; }
  // The air's load per particle as an acceleration (above; 0 outside the chambers).
  void assign(const Particles& P, std::vector<double>& a_x, std::vector<double>& a_z) const;
  // The air's pressure at (x, z) as the load spreads it: p_c (1 - G(eta(x) - z)) in a
  // chamber below its ceiling, G the kernel's smoothed step (G' = Wbar, G(0) = 1/2), else 0.
  // On a wall it adds to the water's pressure, which rises from 0 to p_c across the layer:
  // the two together are p_c plus the hydrostatic pressure (the load on a chamber's walls).
  double air_pressure(double x, double z) const;
  // After a step of dt ending at t: level, flux, the surface and the pressure for the next
  // step. eta(x): the SPH surface (NaN where dry); w(x): its vertical velocity (NaN where
  // dry). start(): the first reading, at t.
  using Reading = std::function<double(double)>;
  void update(const Reading& eta, const Reading& w, double t, double dt);
  void start(const Reading& eta, double t);
  void serialize(Archive& a);

 private:
  double level(std::size_t k, const std::function<double(double)>& eta) const;  // (also of w)
  void read_surface(std::size_t k, const std::function<double(double)>& eta);
  double marginal(double d) const;  // Wbar(|d|), from the table
  double smoothed_step(double d) const;  // G(d), from the table
  double surface_at(std::size_t k, double x, double& slope) const;  // eta and eta' at x
  double pto_pressure(std::size_t k, double t) const;
  double pto_flux(std::size_t k, double p) const;           // q_pto(p), compressible air
  double compress(std::size_t k, double q, double t, double dt) const;  // p_c at t, after dt
  std::vector<ChamberConfig> cfg_;
  std::vector<ChamberState> state_;
  std::vector<std::vector<double>> surface_;  // per chamber: eta at its parts' midpoints
  std::vector<double> marginal_;              // Wbar at d = j * marginal_step_
  std::vector<double> step_;                  // G at d = j * marginal_step_
  double marginal_step_ = 0.0;
  double h_ = 0.0;
};

}  // namespace hywave::sph

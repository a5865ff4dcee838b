// Pneumatic chambers (sph/chamber.hpp): the air's pressure reaches the water. A chamber
// over the whole of a closed tank at a constant 200 Pa raises the pressure everywhere below
// the surface layer (one kernel support, 0.08 m at dx = 0.02, over which the load is
// spread) by 200 Pa (the water cannot move: the level stays); the open chamber changes
// nothing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"

using namespace hywave;

namespace {

// the pressure at (0.3, z) for z = -0.27 and -0.12, averaged over t in [1, 2] s, with the
// chamber at `pressure`
std::array<double, 2> mean_pressure(double pressure, const char* scheme) {
  const io::Case c = io::read_case_text(std::string(R"(
name: chamber
water_depth: 0.3
tank: {x_min: 0.0, x_max: 0.6}
time: {end: 3.0}
sph: {x_min: 0.0, x_max: 0.6, dx: 0.02, scheme: )") + scheme + "}\n", "chamber.yaml");
  sph::FlumeConfig cfg = flume_config(c);
  sph::ChamberConfig ch;
  ch.name = "all";
  ch.x_min = 0.0, ch.x_max = 0.6, ch.ceiling = 0.2;
  ch.pto = sph::ChamberConfig::Pto::constant;
  ch.pressure = pressure, ch.ramp_time = 0.5;
  cfg.chambers.push_back(ch);
  sph::Flume flume(cfg);
  std::array<double, 2> s{0.0, 0.0};
  int n = 0;
  while (flume.time() < 2.0) {
    flume.step();
    if (flume.time() < 1.0) continue;
    double p, u, w;
    for (int k = 0; k < 2; ++k)
      if (flume.probe(0.3, k == 0 ? -0.27 : -0.12, p, u, w)) s[k] += p;
    ++n;
  }
  EXPECT_NEAR(flume.chambers()->states()[0].pressure, pressure, 1e-12);
  return {s[0] / n, s[1] / n};
}

}  // namespace

TEST(SphChamber, ConstantPressureRaisesTheWatersPressureByIt) {
  for (const char* scheme : {"dual", "paper"}) {
    const auto with = mean_pressure(200.0, scheme), without = mean_pressure(0.0, scheme);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(with[k] - without[k], 200.0, 0.03 * 200.0) << scheme << " " << k;
  }
}

// Compressible air (chamber.hpp) against the linearised adiabatic chamber, with the level
// prescribed: eta_c = A sin(w t) drives q = b A w cos(w t), and with a linear PTO
//   dp/dt = (gamma p_atm / V0) (q - p / K)  gives  p = K q / (1 + i w tau),  tau = K V0 / (gamma p_atm):
// the pressure's amplitude K |q| / sqrt(1 + (w tau)^2) and its lag atan(w tau) behind q.
// Incompressible air holds p = K q.
TEST(SphChamber, CompressibleAirLagsTheFluxAsTheLinearisedAdiabaticChamber) {
  const double b = 0.5, ceiling = 0.2, A = 0.002, w = 2.0 * M_PI / 1.5, K = 2.0e5;
  for (bool compressible : {true, false}) {
    sph::ChamberConfig c;
    c.name = "owc", c.x_min = 0.0, c.x_max = b, c.ceiling = ceiling;
    c.pto = sph::ChamberConfig::Pto::linear, c.coefficient = K;
    c.filter_time = 0.0, c.compressible = compressible;
    sph::Chambers ch({c}, sph::Kernel(sph::KernelType::gaussian, 0.0133));
    double t = 0.0;
    const double dt = 1e-4;
    ch.start([&](double) { return A * std::sin(w * t); }, t);
    double pc = 0.0, ps = 0.0, qc = 0.0, qs = 0.0, wc = 0.0, ws = 0.0, e_pto = 0.0;
    int n = 0;
    while (t < 12.0 - 1e-12) {
      t += dt;
      ch.update([&](double) { return A * std::sin(w * t); }, [&](double) { return A * w * std::cos(w * t); },
                t, dt);
      if (t <= 6.0) continue;  // past the transient (tau = 0.14 s: w tau = 0.59)
      const auto& s = ch.states()[0];
      pc += s.pressure * std::cos(w * t), ps += s.pressure * std::sin(w * t);
      qc += s.flux * std::cos(w * t), qs += s.flux * std::sin(w * t);
      wc += s.flux_w * std::cos(w * t), ws += s.flux_w * std::sin(w * t);
      e_pto += s.power() * dt;
      ++n;
    }
    const double q_amp = b * A * w, tau = K * b * ceiling / (1.4 * 101325.0);
    const double p_amp = 2.0 * std::hypot(pc, ps) / n, q_meas = 2.0 * std::hypot(qc, qs) / n;
    const double lag = std::atan2(ps, pc) - std::atan2(qs, qc);  // p behind q
    EXPECT_NEAR(q_meas, q_amp, 1e-3 * q_amp);
    // the flux read from the surface's vertical velocity, b w: the same
    EXPECT_NEAR(2.0 * std::hypot(wc, ws) / n, q_amp, 1e-3 * q_amp);
    if (compressible) {
      EXPECT_NEAR(p_amp, K * q_amp / std::hypot(1.0, w * tau), 2e-3 * K * q_amp);
      EXPECT_NEAR(lag, std::atan(w * tau), 0.05 * std::atan(w * tau));
    } else {
      EXPECT_NEAR(p_amp, K * q_amp, 1e-3 * K * q_amp);
      EXPECT_NEAR(lag, 0.0, 1e-3);
    }
    // the PTO's mean power: |p|^2 / (2 K) either way (p = K q_pto)
    EXPECT_NEAR(e_pto / 6.0, p_amp * p_amp / (2.0 * K), 0.01 * p_amp * p_amp / (2.0 * K));
  }
}

// The orifice with compressible air: under a steady flux the pressure settles at the
// orifice's law, rho_air / (2 C_d^2 eps^2) q^2 / b^2.
TEST(SphChamber, CompressibleOrificeSettlesAtItsSteadyLaw) {
  const double b = 0.5, q = 0.002;
  sph::ChamberConfig c;
  c.name = "owc", c.x_min = 0.0, c.x_max = b, c.ceiling = 0.3;
  c.pto = sph::ChamberConfig::Pto::quadratic, c.opening_ratio = 0.007, c.discharge_coefficient = 0.6;
  c.filter_time = 0.0, c.compressible = true;
  sph::Chambers ch({c}, sph::Kernel(sph::KernelType::gaussian, 0.0133));
  double t = 0.0;
  const double dt = 1e-4;
  auto level = [&](double) { return q / b * t; };  // rising at q / b
  ch.start(level, t);
  auto rise = [&](double) { return q / b; };
  while (t < 0.5) t += dt, ch.update(level, rise, t, dt);
  const double cde = 0.6 * 0.007, law = 1.225 / (2.0 * cde * cde) * q * q / (b * b);
  EXPECT_NEAR(ch.states()[0].pressure, law, 2e-3 * law);
  EXPECT_NEAR(ch.states()[0].pto_flux, q, 2e-3 * q);
}

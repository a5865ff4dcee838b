// The SPH's dissipation: the energy budget of the right-hand side (sph/dissipation.hpp)
// against the right-hand side itself, the riemann viscosity's form, and the decay of a
// standing wave under the default scheme.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/dissipation.hpp"
#include "sph/flume.hpp"
#include "sph/rhs.hpp"
#include "sph/solver.hpp"
#include "sph_fixtures.hpp"

using namespace hywave;
using namespace hywave::sph;

namespace {

// sum over the integrated particles of m u . du/dt and m p/rho^2 drho/dt
struct Rates {
  double momentum = 0, density = 0;
};
Rates rates(const Particles& P, const Kernel& K, const RhsParams& prm) {
  Derivatives D;
  rhs_reference(P, K, prm, D);
  Rates r;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!integrated(P.kind[i])) continue;
    r.momentum += P.m[i] * (P.u[i] * D.du[i] + P.w[i] * D.dw[i]);
    r.density += P.m[i] * prm.c0 * prm.c0 * (P.rho[i] - prm.rho0) / (P.rho[i] * P.rho[i]) * D.drho[i];
  }
  return r;
}

}  // namespace

// Each term's power in the budget is what that term of the right-hand side does to the
// energy: the difference of sum m u.a (or sum m p/rho^2 drho/dt) with the term and
// without it. Water pairs: the viscosity removes energy, the pressure only moves it.
TEST(SphBudget, EachTermIsItsShareOfTheRightHandSide) {
  const double dx = 0.01;
  for (Viscosity v : {Viscosity::artificial, Viscosity::riemann}) {
    Particles P = test::perturbed_block(dx, 30, 20, 3);
    for (std::size_t i = 0; i < P.size(); ++i)  // the equation of state of the budget
      P.p[i] = 20.0 * 20.0 * (P.rho[i] - 1000.0);
    Kernel K(KernelType::gaussian, 1.33 * dx);
    RhsParams prm;
    prm.h = K.h();
    prm.c0 = 20.0;
    prm.viscosity = v;
    prm.alpha = 0.05;
    CellList cells(K.support());
    cells.build(P.x.data(), P.z.data(), P.size());
    const TermPowers b = term_powers(P, K, prm, cells, -1.0, 1.0);
    RhsParams no_visc = prm, no_delta = prm;
    no_visc.alpha = 0.0;
    no_visc.viscosity = Viscosity::artificial;
    no_delta.delta = 0.0;
    const Rates all = rates(P, K, prm), nv = rates(P, K, no_visc), nd = rates(P, K, no_delta);
    const double visc = all.momentum - nv.momentum, delta = all.density - nd.density;
    std::printf("%s: viscous %.6e (rhs %.6e), delta %.6e (rhs %.6e), pressure %.3e, walls %.3e\n",
                v == Viscosity::artificial ? "artificial" : "riemann", b.viscous + b.viscous_walls, visc,
                b.delta + b.delta_walls, delta, b.pressure, b.pressure_walls);
    EXPECT_LT(b.viscous, 0.0);
    EXPECT_NEAR(b.viscous + b.viscous_walls, visc, 1e-9 * std::abs(visc));
    EXPECT_NEAR(b.delta + b.delta_walls, delta, 1e-9 * std::abs(delta));
    // pressure and continuity over water pairs: antisymmetric, zero to round-off
    EXPECT_LT(std::abs(b.pressure), 1e-9 * std::abs(b.pressure_walls) + 1e-9 * std::abs(visc));
    // and the whole budget is the right-hand side's energy rate (gravity's work apart)
    RhsParams no_g = prm;
    no_g.gz = 0.0;
    const Rates ng = rates(P, K, no_g);
    const double sum = b.viscous + b.viscous_walls + b.delta + b.delta_walls + b.pressure + b.pressure_walls;
    EXPECT_NEAR(sum, ng.momentum + ng.density, 1e-9 * std::abs(visc));
  }
}

// The riemann viscosity: nothing where a pair separates, quadratic in the approach speed
// while eta dU < c0, the acoustic rho c0 dU beyond; symmetric in the pair.
TEST(SphRiemannViscosity, VanishesInExpansionQuadraticThenAcoustic) {
  RhsParams prm;
  prm.c0 = 20.0;
  prm.riemann_limiter = 3.0;
  prm.alpha = 0.0;  // the limiter alone
  const ViscousPressure<Viscosity::riemann> q(prm);
  const double r2 = 1e-4, r = 1e-2;
  EXPECT_EQ(q(+0.5 * r, r2, 1000.0, 1000.0), 0.0);        // separating at 0.5 m/s
  EXPECT_NEAR(q(-0.1 * r, r2, 1000.0, 1000.0), 1000.0 * 3.0 * 0.1 * 0.1, 1e-9);
  EXPECT_NEAR(q(-0.2 * r, r2, 1000.0, 1000.0) / q(-0.1 * r, r2, 1000.0, 1000.0), 4.0, 1e-12);
  EXPECT_NEAR(q(-10.0 * r, r2, 1000.0, 1000.0), 1000.0 * 20.0 * 10.0, 1e-6);  // eta dU > c0
  EXPECT_EQ(q(-0.3 * r, r2, 1000.0, 1010.0), q(-0.3 * r, r2, 1010.0, 1000.0));
}

namespace {

// The first mode's decay rate of the standing wave of cases/verification/sph_standing_wave.yaml
// at dx = 0.02 over `periods` periods: (eta(0.03) - eta(0.97))/2 sampled every 0.01 s, its
// largest |value| in each half period, a log-linear fit from the second period on (the
// first holds the start's transient, as in tools/sph_standing_wave.py).
double standing_wave_decay(const std::string& viscosity, int periods) {
  const double T = 1.1818;
  io::Case c = io::read_case_text(R"(
name: standing_wave_decay
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 8.0, dt: auto, cfl: 0.25}
initial: {type: standing_wave, amplitude: 0.04, wavelength: 2.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.02, kernel: gaussian}
)", "standing_wave_decay.yaml", {{"sph.viscosity", viscosity}});
  sph::Flume flume(flume_config(c));
  const int halves = 2 * periods;
  std::vector<double> peak(static_cast<std::size_t>(halves), 0.0);
  while (flume.time() < periods * T - 1e-9) {
    flume.step(std::floor(flume.time() / 0.01 + 1.0 + 1e-9) * 0.01);
    const double t = flume.time(), mode = 0.5 * (flume.eta_at(0.03) - flume.eta_at(0.97));
    const int k = std::min(halves - 1, static_cast<int>(t / (0.5 * T)));
    peak[static_cast<std::size_t>(k)] = std::max(peak[static_cast<std::size_t>(k)], std::abs(mode));
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int k = 2; k < halves; ++k) {
    const double t = (k + 0.5) * 0.5 * T, y = std::log(peak[static_cast<std::size_t>(k)]);
    sx += t, sy += y, sxx += t * t, sxy += t * y, ++n;
  }
  return -(n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

// The riemann viscosity keeps the standing wave that the artificial viscosity damps: over
// periods 1-5 at dx = 0.02 its first mode decays at half the artificial viscosity's rate
// (measured 0.0114 against 0.0228 1/s; over periods 2-8 of the 10 s run 0.0090 against
// 0.0195, docs/validation/sph_dissipation.md): the check fails well before the rate goes
// back to the artificial one. The artificial rate stays that of its own model,
// 2 nu k^2 = 0.0145 1/s, within a factor 0.7-2. Both runs take about 14 s of CPU.
TEST(SphDissipation, RiemannViscosityHalvesTheStandingWavesDecay) {
  const double artificial = standing_wave_decay("artificial", 5);
  const double riemann = standing_wave_decay("riemann", 5);
  std::printf("first-mode decay over periods 1-5, dx = 0.02: artificial %.4f 1/s, riemann %.4f 1/s\n", artificial,
              riemann);
  EXPECT_GT(artificial, 0.7 * 0.0145);
  EXPECT_LT(artificial, 2.0 * 0.0145);
  EXPECT_LT(riemann, 0.6 * artificial);
  EXPECT_GT(riemann, -0.002);  // and it does not grow
}

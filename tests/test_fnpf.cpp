// FNPF solver: stencils, the discrete Laplace operator, the standing-wave period
// against linear dispersion (with convergence orders), kinematics, conservation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fnpf/stencils.hpp"
#include "fnpf/tank.hpp"

using namespace hywave::fnpf;

namespace {

double omega_linear(double k, double h, double g) { return std::sqrt(g * k * std::tanh(k * h)); }

// Period of a linear standing wave eta = A cos(k x) in a walled tank of one wavelength,
// from the zero up-crossings of eta at x = 0 over three periods. Optionally with the
// Savitzky-Golay filter every `filter_every` steps and a two-node sawtooth of amplitude
// `sawtooth` A on top; crest (the third period's, at x = 0) and the sawtooth left at the
// end are returned in units of A.
struct StandingResult {
  double period_error;
  double mean_iterations;
  double crest = 0.0, sawtooth = 0.0;
};
StandingResult standing_wave(int ppw, int nz, int order, double kh = 1.0, int steps_per_period = 160,
                             int filter_every = 0, double sawtooth = 0.0) {
  const double g = 9.81, h = 1.0, k = kh / h, L = 2 * M_PI / k;
  TankConfig c;
  c.x_min = 0;
  c.x_max = L;
  c.nx = ppw + 1;
  c.nz = nz;
  c.order = order;
  c.gravity = g;
  c.solver.tolerance = 1e-12;
  c.filter_every = filter_every;
  Tank tank(c, [h](double) { return h; }, 0.0);
  const double A = 1e-5 * h;  // linear regime
  std::vector<double> eta(c.nx), phi(c.nx, 0.0);
  for (int i = 0; i < c.nx; ++i)
    eta[i] = A * (std::cos(k * tank.grid().x(i)) + (i % 2 ? -sawtooth : sawtooth));
  tank.set_state(eta, phi);
  const double T = 2 * M_PI / omega_linear(k, h, g), dt = T / steps_per_period;
  double t = 0, prev = tank.eta()[0], crest = 0;
  std::vector<double> down;  // eta(0) starts at a crest: use down-crossings
  for (int n = 0; n < 3 * steps_per_period + 10; ++n) {
    tank.step(t, dt);
    t += dt;
    const double e = tank.eta()[0];
    if (n >= 3 * steps_per_period - steps_per_period / 2) crest = std::max(crest, e);
    if (prev > 0 && e <= 0) down.push_back(t - dt + dt * prev / (prev - e));
    prev = e;
  }
  // the sawtooth from the fourth difference: 16 s for (-1)^i s; the wave's own is (k dx)^4 A
  double saw = 0;
  const auto& e = tank.eta();
  for (int i = 2; i < c.nx - 2; ++i)
    saw = std::max(saw, std::abs(e[i - 2] - 4 * e[i - 1] + 6 * e[i] - 4 * e[i + 1] + e[i + 2]) / 16);
  const double Tnum = (down.back() - down.front()) / (down.size() - 1);
  return {(Tnum - T) / T, double(tank.solver_stats().iterations) / tank.solver_stats().solves,
          crest / A, saw / A};
}

}  // namespace

TEST(Stencils, FornbergExactForPolynomials) {
  std::vector<double> nodes = {0.0, 0.13, 0.31, 0.52, 0.7, 0.93, 1.0};
  auto c = fornberg_weights(0.4, nodes, 2);
  // exact up to degree 6 for first and second derivatives of x^5
  double d1 = 0, d2 = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    d1 += c[1][k] * std::pow(nodes[k], 5);
    d2 += c[2][k] * std::pow(nodes[k], 5);
  }
  EXPECT_NEAR(d1, 5 * std::pow(0.4, 4), 1e-11);
  EXPECT_NEAR(d2, 20 * std::pow(0.4, 3), 1e-9);
}

TEST(Stencils, CentredOrderOfAccuracy) {
  // error of d/dx sin at x = 0.3 falls as dx^(2a)
  for (int a : {1, 2, 3}) {
    double e[2];
    for (int r = 0; r < 2; ++r) {
      const double dx = 0.1 / (1 << r);
      auto w = centred_weights(a, dx, 1);
      double d = 0;
      for (int k = -a; k <= a; ++k) d += w[k + a] * std::sin(0.3 + k * dx);
      e[r] = std::abs(d - std::cos(0.3));
    }
    EXPECT_NEAR(std::log2(e[0] / e[1]), 2 * a, 0.15) << "a = " << a;
  }
}

// The discrete operator solves for Phi from phi_s; compared with the exact harmonic
// Phi = cosh(k(z+h)) cos(kx) under a wavy (non-flat) surface, flat bed. The error must
// fall at the stencil order when x and sigma are refined together.
TEST(Laplace, SolutionConvergesAtStencilOrder) {
  const double h = 1.0, k = 1.0, L = 2 * M_PI / k;
  for (int order : {2, 4}) {
    double err[2];
    for (int r = 0; r < 2; ++r) {
      const int n = 16 << r;
      TankConfig c;
      c.x_min = 0;
      c.x_max = L;
      c.nx = n + 1;
      c.nz = n / 2 + 1;
      c.order = order;
      c.solver.tolerance = 1e-13;
      c.solver.max_iterations = 200;
      Tank tank(c, [h](double) { return h; }, 0.0);
      std::vector<double> eta(c.nx), phi(c.nx);
      for (int i = 0; i < c.nx; ++i) {
        const double x = tank.grid().x(i);
        eta[i] = 0.1 * std::cos(k * x);
        phi[i] = std::cosh(k * (eta[i] + h)) * std::cos(k * x);
      }
      tank.set_state(eta, phi);
      const auto& g = tank.grid();
      double e = 0;
      for (int i = 0; i < c.nx; ++i)
        for (int j = 0; j < c.nz; ++j) {
          const double z = g.sigma[j] * (eta[i] + h) - h;
          const double exact = std::cosh(k * (z + h)) * std::cos(k * g.x(i));
          e = std::max(e, std::abs(tank.Phi()[(i + g.a) * c.nz + j] - exact));
        }
      err[r] = e;
    }
    const double observed = std::log2(err[0] / err[1]);
    EXPECT_GT(observed, order - 0.5) << "order " << order << " errors " << err[0] << ", " << err[1];
  }
}

// The default resolution: period error <= 1e-3 at 32 points per wavelength, 10 sigma levels,
// order 6 (docs/validation/fnpf_standing_wave.md).
TEST(StandingWave, PeriodWithinOnePerMilleAtDefaultResolution) {
  const StandingResult r = standing_wave(32, 10, 6);
  EXPECT_LT(std::abs(r.period_error), 1e-3);
  EXPECT_LT(r.mean_iterations, 8.0);  // the linearised LU preconditioner keeps GMRES short
}

TEST(StandingWave, PeriodErrorFallsAtSecondOrderForOrderTwo) {
  // x and sigma refined together, order-2 stencils: error ~ dx^2
  const double e1 = std::abs(standing_wave(8, 5, 2).period_error);
  const double e2 = std::abs(standing_wave(16, 9, 2).period_error);
  const double e3 = std::abs(standing_wave(32, 17, 2).period_error);
  EXPECT_NEAR(std::log2(e1 / e2), 2.0, 0.35);
  EXPECT_NEAR(std::log2(e2 / e3), 2.0, 0.35);
}

TEST(StandingWave, PeriodErrorFallsAtFourthOrderForOrderFour) {
  const double e1 = std::abs(standing_wave(8, 5, 4).period_error);
  const double e2 = std::abs(standing_wave(16, 9, 4).period_error);
  EXPECT_GT(std::log2(e1 / e2), 3.5);
}

// Kinematics (P33-P36): velocity between nodes against the exact field of a harmonic
// potential; fourth-order (or better) convergence of the interpolation.
TEST(Kinematics, VelocityBetweenNodesConverges) {
  const double h = 1.0, k = 1.0, L = 2 * M_PI / k;
  double err[2];
  for (int r = 0; r < 2; ++r) {
    const int n = 32 << r;
    TankConfig c;
    c.x_min = 0;
    c.x_max = L;
    c.nx = n + 1;
    c.nz = n / 2 + 1;
    c.order = 6;
    c.solver.tolerance = 1e-13;
    c.solver.max_iterations = 200;
    Tank tank(c, [h](double) { return h; }, 0.0);
    std::vector<double> eta(c.nx, 0.0), phi(c.nx);
    for (int i = 0; i < c.nx; ++i) phi[i] = std::cosh(k * h) * std::cos(k * tank.grid().x(i));
    tank.set_state(eta, phi);
    double e = 0;
    for (double x : {0.37, 1.91, 3.3, 5.05})
      for (double z : {-0.83, -0.41, -0.07}) {
        double u, w;
        tank.velocity_at(x, z, u, w);
        const double ue = -k * std::cosh(k * (z + h)) * std::sin(k * x);
        const double we = k * std::sinh(k * (z + h)) * std::cos(k * x);
        e = std::max({e, std::abs(u - ue), std::abs(w - we)});
      }
    err[r] = e;
  }
  EXPECT_LT(err[0], 1e-4);
  EXPECT_GT(std::log2(err[0] / err[1]), 3.5);
}

// A closed tank conserves its water volume: the integral of eta stays put.
TEST(Conservation, VolumeKeptInClosedTank) {
  TankConfig c;
  c.x_min = 0;
  c.x_max = 4.0;
  c.nx = 81;
  c.nz = 10;
  Tank tank(c, [](double x) { return 0.5 - 0.2 * std::exp(-(x - 2) * (x - 2)); }, 0.1);
  std::vector<double> eta(c.nx), phi(c.nx, 0.0);
  for (int i = 0; i < c.nx; ++i) eta[i] = 0.02 * std::cos(M_PI * tank.grid().x(i) / 2.0);
  tank.set_state(eta, phi);
  const double V0 = tank.volume();
  double t = 0;
  for (int n = 0; n < 200; ++n, t += 0.01) tank.step(t, 0.01);
  EXPECT_LT(std::abs(tank.volume() - V0) / V0, 1e-6);
  EXPECT_GT(std::abs(tank.eta()[0] - eta[0]), 1e-4);  // the surface did move
}

// The Savitzky-Golay filter (fnpf.filter; OceanWave3D's remedy for grid-scale modes): applied
// every step it must leave a resolved standing wave's period and height alone and take out
// a two-node sawtooth, the mode that grew at case 6's coupling/absorbing junction.
TEST(Filter, KeepsAResolvedStandingWaveAndRemovesTheTwoNodeMode) {
  const StandingResult clean = standing_wave(64, 10, 6), noisy = standing_wave(64, 10, 6, 1.0, 160, 0, 0.01),
                       filtered = standing_wave(64, 10, 6, 1.0, 160, 1, 0.01);
  EXPECT_GT(noisy.sawtooth, 1e-3);                                       // unfiltered, it stays
  EXPECT_LT(filtered.sawtooth, 2e-2 * noisy.sawtooth);                   // filtered, it is gone
  EXPECT_LT(std::abs(filtered.period_error), 1e-3);                      // period within 1 per mille
  EXPECT_LT(std::abs(filtered.period_error - clean.period_error), 2e-4);  // and barely moved
  EXPECT_LT(std::abs(filtered.crest - clean.crest), 1e-3);               // height within 0.1 %
}

// The SPH's dissipation: the energy budget of the right-hand side (sph/dissipation.hpp)
// against the right-hand side itself, the riemann viscosity's form, and the decay of a
// standing wave under the default scheme.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/dissipation.hpp"
#include "sph/flume.hpp"
#include "sph/rhs.hpp"
#include "sph/solver.hpp"

using namespace hywave;
using namespace hywave::sph;

namespace {

// Water on a lattice with a free surface, a bed of ghosts below, random perturbations.
Particles disturbed_water(double dx, int nx, int nz, unsigned seed) {
  Particles P;
  add_fluid_block(P, 0.0, nx * dx, 0.0, nz * dx, dx, 1000.0, 20.0, 9.81);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < nx; ++i)
      P.add((i + 0.5) * dx, -(k + 0.5) * dx, 0.0, 0.0, 1000.0, 1000.0 * dx * dx, Kind::ghost);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] += 0.1 * dx * U(gen);
    P.z[i] += 0.1 * dx * U(gen);
    P.u[i] = 0.5 * U(gen);
    P.w[i] = 0.5 * U(gen);
    P.rho[i] *= 1.0 + 1e-3 * U(gen);
    P.p[i] = 400.0 * (P.rho[i] - 1000.0);
  }
  return P;
}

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
    Particles P = disturbed_water(dx, 30, 20, 3);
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

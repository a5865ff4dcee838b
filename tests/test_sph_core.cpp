// SPH core: kernels, cell list, particles, the delta-SPH right-hand side (fast vs the
// reference, thread determinism, momentum conservation, rest state) and the order of
// the predictor-corrector.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <random>
#include <set>

#include "core/error.hpp"
#include "sph/rhs.hpp"
#include "sph/solver.hpp"
#include "sph_fixtures.hpp"

using namespace hywave::sph;
using hywave::sph::test::perturbed_block;
using hywave::sph::test::still_block;
using hywave::sph::test::weightless;

namespace {

constexpr KernelType kKernels[] = {KernelType::gaussian, KernelType::wendland_c2};
constexpr Viscosity kViscosities[] = {Viscosity::artificial, Viscosity::riemann};

RhsParams params(double h, double gz = -9.81) {
  RhsParams prm;
  prm.h = h;
  prm.c0 = 20.0;
  prm.gz = gz;
  return prm;
}

double max_abs(const std::vector<double>& a) {
  double m = 0.0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

TEST(SphKernel, ExactNormalisationAndDerivative) {
  for (KernelType t : kKernels) {
    const double h = 0.7;
    Kernel K(t, h);
    // int W 2 pi r dr over the support, midpoint rule
    const int n = 200000;
    const double dr = K.support() / n;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      const double r = (k + 0.5) * dr;
      sum += K.W(r * r) * 2.0 * M_PI * r * dr;
    }
    EXPECT_NEAR(sum, 1.0, 1e-9) << Kernel::name(t);
    // F = W'(r)/r against a central difference; zero at and beyond the support
    for (double r : {0.1, 0.5, 1.0, 1.3, 1.9}) {
      const double e = 1e-6;
      const double dW = (K.W((r + e) * (r + e)) - K.W((r - e) * (r - e))) / (2 * e);
      EXPECT_NEAR(K.F(r * r), dW / r, 1e-7 * std::abs(dW / r)) << Kernel::name(t) << " r=" << r;
    }
    EXPECT_EQ(K.W(K.support2()), 0.0);
    EXPECT_EQ(K.F(K.support2() * 1.01), 0.0);
    EXPECT_NEAR(K.W(K.support2() * (1 - 1e-12)), 0.0, 1e-9 * K.W(0.0));  // continuous at the edge
  }
}

TEST(SphKernel, LatticeConsistency) {
  // Sum_j W V_j = 1 and B = sum_j (r_j - r_i) (x) gradW V_j = I at a bulk lattice point.
  const double dx = 0.01;
  for (KernelType t : kKernels) {
    Kernel K(t, 1.33 * dx);
    double s = 0.0, bxx = 0.0, bxz = 0.0, bzz = 0.0;
    for (int i = -6; i <= 6; ++i)
      for (int k = -6; k <= 6; ++k) {
        const double rx = i * dx, rz = k * dx, r2 = rx * rx + rz * rz;
        s += K.W(r2) * dx * dx;
        const double F = K.F(r2);  // gradW = -F r_ji
        bxx += -F * rx * rx * dx * dx;
        bxz += -F * rx * rz * dx * dx;
        bzz += -F * rz * rz * dx * dx;
      }
    // Gaussian: 1e-3 from the truncation at 3h; Wendland C2 at h/dx = 1.33 is a coarse
    // quadrature (measured: sum W V - 1 = 9e-3, B - I = -2e-2)
    const bool gauss = t == KernelType::gaussian;
    const double tol_s = gauss ? 1e-3 : 1.2e-2, tol_b = gauss ? 2e-3 : 3e-2;
    std::printf("%s: sum W V - 1 = %.2e, B_xx - 1 = %.2e\n", Kernel::name(t), s - 1, bxx - 1);
    EXPECT_NEAR(s, 1.0, tol_s) << Kernel::name(t);
    EXPECT_NEAR(bxx, 1.0, tol_b) << Kernel::name(t);
    EXPECT_NEAR(bzz, 1.0, tol_b) << Kernel::name(t);
    EXPECT_NEAR(bxz, 0.0, 1e-12) << Kernel::name(t);
  }
}

TEST(SphCellList, FindsAllNeighboursAndSorts) {
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> U(-1.0, 2.0);
  std::vector<double> x(500), z(500);
  for (auto& v : x) v = U(gen);
  for (auto& v : z) v = U(gen);
  const double R = 0.25;
  CellList cells(R);
  cells.build(x.data(), z.data(), x.size());
  // queries inside and outside (left of / below) the box
  for (auto [px, pz] : {std::pair{0.3, 0.4}, std::pair{-1.1, -1.05}, std::pair{2.1, 0.0}}) {
    std::set<std::size_t> found, expect;
    cells.for_each_near(px, pz, [&](std::size_t j) {
      if ((x[j] - px) * (x[j] - px) + (z[j] - pz) * (z[j] - pz) < R * R) found.insert(j);
    });
    for (std::size_t j = 0; j < x.size(); ++j)
      if ((x[j] - px) * (x[j] - px) + (z[j] - pz) * (z[j] - pz) < R * R) expect.insert(j);
    EXPECT_EQ(found, expect);
  }
  // a point well left of the box has no cell: nothing visited
  int visited = 0;
  cells.for_each_near(-5.0, 0.0, [&](std::size_t) { ++visited; });
  EXPECT_EQ(visited, 0);
  auto order = cells.order();
  std::sort(order.begin(), order.end());
  for (std::size_t k = 0; k < order.size(); ++k) ASSERT_EQ(order[k], k);
}

TEST(SphParticles, AddRemovePermuteKeepIdsAndArrays) {
  Particles P;
  for (int i = 0; i < 10; ++i) P.add(i, -i, 0.1 * i, 0.2 * i, 1000 + i, 0.1, Kind::fluid);
  P.remove({7, 2, 4});
  ASSERT_EQ(P.size(), 7u);
  auto consistent = [&] {
    for (auto* a : {&P.z, &P.u, &P.w, &P.rho, &P.p, &P.m}) ASSERT_EQ(a->size(), P.size());
    ASSERT_EQ(P.kind.size(), P.size());
    ASSERT_EQ(P.id.size(), P.size());
    ASSERT_EQ(P.free_surface.size(), P.size());
    std::set<std::int64_t> ids(P.id.begin(), P.id.end());
    ASSERT_EQ(ids.size(), P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {  // fields travel with their id
      ASSERT_EQ(P.x[i], double(P.id[i]));
      ASSERT_EQ(P.rho[i], 1000.0 + P.id[i]);
    }
  };
  consistent();
  for (auto id : {2, 4, 7}) EXPECT_EQ(std::count(P.id.begin(), P.id.end(), id), 0);
  P.permute({6, 5, 4, 3, 2, 1, 0});
  consistent();
  EXPECT_EQ(P.id[0], 9);
  const std::size_t k = P.add(42, -42, 0, 0, 1042, 0.1, Kind::ghost);
  EXPECT_EQ(P.id[k], 10);  // ids are never reused
  P.x[k] = 10;
  P.rho[k] = 1010;
  consistent();
  EXPECT_THROW(P.remove({1, 1}), std::invalid_argument);
  EXPECT_THROW(P.remove({100}), std::out_of_range);
  P.reserve(100);
  consistent();
}

TEST(SphRhs, FastEqualsReferenceAndIsThreadDeterministic) {
  const double dx = 0.01;
  for (Viscosity v : kViscosities)
  for (KernelType t : kKernels) {
    Particles P = perturbed_block(dx, 40, 20, 11);
    Kernel K(t, 1.33 * dx);
    RhsParams prm = params(K.h());
    prm.viscosity = v;
    Derivatives ref, fast1, fast2;
    rhs_reference(P, K, prm, ref);
    const double skin = 0.1 * K.h();
    CellList cells(K.support() + skin);
    cells.build(P.x.data(), P.z.data(), P.size());
    FastRhs rhs;
    rhs.build(P, cells, K.support() + skin);
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    rhs.evaluate(P, K, prm, fast1);
    omp_set_num_threads(2);
    rhs.evaluate(P, K, prm, fast2);
    omp_set_num_threads(threads);
    EXPECT_GT(rhs.mean_neighbours(), t == KernelType::gaussian ? 35 : 15);
    auto agree = [&](const std::vector<double>& a, const std::vector<double>& b, const char* w) {
      const double scale = max_abs(b);
      ASSERT_GT(scale, 0.0) << w;
      for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_NEAR(a[i], b[i], 1e-12 * scale) << Kernel::name(t) << " " << w << " i=" << i;
    };
    agree(fast1.drho, ref.drho, "drho");
    agree(fast1.du, ref.du, "du");
    agree(fast1.dw, ref.dw, "dw");
    agree(fast1.grad_rho_x, ref.grad_rho_x, "grad_rho_x");
    agree(fast1.lambda, ref.lambda, "lambda");
    // some particles (the free surface) use the L = I fallback, most are renormalised
    const auto low = std::count_if(ref.lambda.begin(), ref.lambda.end(),
                                   [&](double l) { return l < prm.renorm_lambda_min; });
    EXPECT_GT(low, 0);
    EXPECT_LT(low, static_cast<long>(P.size() / 4));
    EXPECT_EQ(fast1.drho, fast2.drho);  // bitwise
    EXPECT_EQ(fast1.du, fast2.du);
    EXPECT_EQ(fast1.dw, fast2.dw);
    // ghosts get no derivatives
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::ghost) {
        ASSERT_EQ(ref.du[i], 0.0);
      }
  }
}

TEST(SphRhs, MomentumConservedToRoundOff) {
  // Isolated block, no gravity, random velocities: sum_i m_i du_i = 0 (pressure and
  // viscous terms antisymmetric in i, j), also over whole steps.
  const double dx = 0.01;
  for (Viscosity v : kViscosities)
  for (KernelType t : kKernels) {
    SolverConfig c;
    c.scheme = Scheme::paper;  // the predictor-corrector (P5)
    c.viscosity = v;
    c.dx = dx;
    c.kernel = t;
    c.c0 = 20.0;
    c.gz = 0.0;
    c.alpha = 0.1;  // make the viscous term count
    Solver S(c, perturbed_block(dx, 30, 20, 5, false));
    const Particles& P = S.particles();
    Derivatives D;
    rhs_reference(P, S.kernel(), S.rhs_params(), D);
    double fx = 0.0, fz = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      fx += P.m[i] * D.du[i];
      fz += P.m[i] * D.dw[i];
      scale += P.m[i] * std::hypot(D.du[i], D.dw[i]);
    }
    EXPECT_LT(std::hypot(fx, fz), 1e-13 * scale) << Kernel::name(t);
    auto momentum = [&] {
      double mx = 0.0, mz = 0.0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        mx += P.m[i] * P.u[i];
        mz += P.m[i] * P.w[i];
      }
      return std::pair{mx, mz};
    };
    double mu = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i) mu += P.m[i] * std::hypot(P.u[i], P.w[i]);
    for (int s = 0; s < 3; ++s) {
      const auto [mx0, mz0] = momentum();
      S.step();
      const auto [mx1, mz1] = momentum();
      EXPECT_LT(std::hypot(mx1 - mx0, mz1 - mz0), 1e-14 * mu) << Kernel::name(t);
    }
  }
}

TEST(SphSolver, LatticeAtRestStaysAtRest) {
  for (KernelType t : kKernels) {
    const SolverConfig c = weightless(Scheme::paper, 0.01, t);  // the predictor-corrector (P5)
    Particles P = still_block(c, 0.0, 0.3, 0.0, 0.2);
    const Particles start = P;
    Solver S(c, std::move(P));
    for (int s = 0; s < 10; ++s) S.step();
    const Particles& Q = S.particles();
    EXPECT_EQ(max_abs(Q.u), 0.0);
    EXPECT_EQ(max_abs(Q.w), 0.0);
    for (std::size_t i = 0; i < Q.size(); ++i) ASSERT_EQ(Q.rho[i], c.rho0);
    EXPECT_EQ(S.stats().particle_steps, 10 * static_cast<std::int64_t>(Q.size()));
    EXPECT_GT(S.stats().rhs.seconds(), 0.0);
  }
}

TEST(SphSolver, HydrostaticBlockIsExactEquationOfState) {
  Particles P;
  const double c0 = 20.0, g = 9.81;
  add_fluid_block(P, 0.0, 0.1, 0.0, 0.5, 0.01, 1000.0, c0, g);
  // dp/dz = -rho g between two layers (centred difference of the exact profile)
  const std::size_t a = 0, b = 10;  // two particles one dx apart vertically
  ASSERT_NEAR(P.z[b] - P.z[a], 0.01, 1e-12);
  const double dpdz = (P.p[b] - P.p[a]) / 0.01;
  const double rho_mid = 1000.0 * std::exp(g * (0.5 - 0.5 * (P.z[a] + P.z[b])) / (c0 * c0));
  EXPECT_NEAR(dpdz, -rho_mid * g, 1e-6 * rho_mid * g);
  EXPECT_NEAR(P.m[a], P.rho[a] * 1e-4, 1e-15);
}

TEST(SphSolver, PredictorCorrectorIsSecondOrder) {
  // A circular patch without gravity, initial velocity (x, -z) (Monaghan's elliptic drop):
  // the end state for dt, dt/2, dt/4; successive differences shrink by 2^p.
  auto run = [](int refine) {
    SolverConfig c = weightless(Scheme::paper, 0.02, KernelType::wendland_c2);  // (P5)
    c.c0 = 10.0;
    const double R = 0.2, h = c.h();
    c.fixed_dt = 0.25 * h / c.c0 / refine;
    Particles P = still_block(c, -R, R, -R, R);
    std::vector<std::size_t> outside;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (std::hypot(P.x[i], P.z[i]) > R) outside.push_back(i);
    P.remove(outside);
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.u[i] = P.x[i];
      P.w[i] = -P.z[i];
    }
    Solver S(c, std::move(P));
    for (int s = 0; s < 8 * refine; ++s) S.step();
    // compare by id (the solver reorders particles)
    std::vector<double> state(4 * S.particles().next_id);
    const Particles& Q = S.particles();
    for (std::size_t i = 0; i < Q.size(); ++i) {
      state[4 * Q.id[i] + 0] = Q.x[i];
      state[4 * Q.id[i] + 1] = Q.z[i];
      state[4 * Q.id[i] + 2] = Q.u[i];
      state[4 * Q.id[i] + 3] = Q.w[i];
    }
    return state;
  };
  const auto s1 = run(1), s2 = run(2), s4 = run(4);
  double d12 = 0.0, d24 = 0.0;
  for (std::size_t k = 0; k < s1.size(); ++k) {
    d12 = std::max(d12, std::abs(s1[k] - s2[k]));
    d24 = std::max(d24, std::abs(s2[k] - s4[k]));
  }
  const double order = std::log2(d12 / d24);
  EXPECT_NEAR(order, 2.0, 0.2) << "d12 " << d12 << " d24 " << d24;
}

TEST(SphSolver, BlowUpAndEscapeThrowUnstable) {
  SolverConfig c = weightless(Scheme::paper, 0.01);  // the predictor-corrector (P5)
  c.x_min = -1.0;
  c.x_max = 1.0;
  c.z_min = -1.0;
  c.z_max = 1.0;
  Particles P = still_block(c, 0.0, 0.1, 0.0, 0.1);
  P.add(0.5, 0.5, 1e4, 0.0, c.rho0, c.rho0 * c.dx * c.dx, Kind::fluid);  // isolated, escapes
  SolverConfig c_fixed = c;
  c_fixed.fixed_dt = 1e-3;
  Solver S(c_fixed, P);
  S.after_step.push_back([](Solver&, double) {});
  try {
    S.step();
    FAIL() << "no UnstableError";
  } catch (const hywave::UnstableError& e) {
    EXPECT_NE(std::string(e.what()).find("left the domain"), std::string::npos) << e.what();
  }
  P.u.back() = 0.0;
  P.rho[5] = std::nan("");
  Solver S2(c, P);
  EXPECT_THROW(S2.step(), hywave::UnstableError);
}

TEST(SphSolver, SkinRebuildsMatchRebuildingEveryStep) {
  // The neighbour lists are rebuilt only when a particle has moved more than skin/2;
  // with skin 0 they are rebuilt at every stage (the plain reference). The perturbed block
  // moves at 0.1 m/s, so the skinned run rebuilds far less often, yet both must agree to
  // round-off (pairs beyond the support add exactly zero; only summation order differs).
  for (KernelType t : kKernels) {
    SolverConfig c;
    c.scheme = Scheme::paper;  // the predictor-corrector (P5)
    c.dx = 0.01;
    c.kernel = t;
    c.c0 = 20.0;
    c.sort_every = 0;  // no reordering: particle i is the same particle in both runs
    SolverConfig ref = c;
    ref.skin_over_h = 0.0;
    Solver A(c, perturbed_block(c.dx, 20, 12, 7u));
    Solver B(ref, perturbed_block(c.dx, 20, 12, 7u));
    for (int s = 0; s < 60; ++s) {
      A.step();
      B.step();
    }
    EXPECT_LT(A.stats().neighbour_builds, B.stats().neighbour_builds / 4);
    const Particles &PA = A.particles(), &PB = B.particles();
    for (std::size_t i = 0; i < PA.size(); ++i) {
      ASSERT_NEAR(PA.x[i], PB.x[i], 1e-12) << i;
      ASSERT_NEAR(PA.u[i], PB.u[i], 1e-10) << i;
      ASSERT_NEAR(PA.rho[i], PB.rho[i], 1e-9) << i;
    }
  }
}

// The Gaussian kernel's inline exp (sph/exp_neg.hpp) against std::exp, the plain version:
// within 2 ulp over the kernel's range q^2 in [0, 9] (dense) and beyond to 708, and exact
// at 0 (W(0) enters every density sum).
TEST(SphKernel, InlineExpMatchesStdExpWithinTwoUlp) {
  EXPECT_EQ(exp_neg(0.0), 1.0);
  double worst = 0.0;
  auto check = [&](double s) {
    const double e = std::exp(-s), a = exp_neg(s);
    const double ulp = std::nextafter(e, 2.0 * e + 1.0) - e;
    worst = std::max(worst, std::abs(a - e) / ulp);
  };
  for (int i = 0; i <= 900000; ++i) check(9.0 * i / 900000.0);
  for (int i = 0; i <= 100000; ++i) check(9.0 + 699.0 * i / 100000.0);
  std::printf("exp_neg: worst %.2f ulp\n", worst);
  EXPECT_LE(worst, 2.0);
}

TEST(SphConfiguration, GivesTheFastRhsWhereItWasFormedAndIsThreadDeterministic) {
  // The frozen configuration evaluated at the positions it was formed at is the delta-SPH
  // right-hand side; its pair data are float, so it agrees to float rounding.
  const double dx = 0.01;
  for (Viscosity v : kViscosities)
  for (KernelType t : kKernels) {
    Particles P = perturbed_block(dx, 40, 20, 17);
    Kernel K(t, 1.33 * dx);
    RhsParams prm = params(K.h());
    prm.viscosity = v;
    CellList cells(K.support() + 0.3 * K.h());
    cells.build(P.x.data(), P.z.data(), P.size());
    FastRhs fast;
    fast.build(P, cells, cells.cell());
    Derivatives ref, d1, d2;
    fast.evaluate(P, K, prm, ref);
    Configuration conf;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    conf.form(P, K, prm, cells);
    conf.evaluate(P, prm, d1);
    omp_set_num_threads(2);
    Configuration conf2;
    conf2.form(P, K, prm, cells);
    conf2.evaluate(P, prm, d2);
    omp_set_num_threads(threads);
    EXPECT_NEAR(conf.mean_neighbours(), fast.mean_neighbours(), 1e-12);
    auto agree = [&](const std::vector<double>& a, const std::vector<double>& b, const char* w) {
      const double scale = max_abs(b);
      ASSERT_GT(scale, 0.0) << w;
      for (std::size_t i = 0; i < a.size(); ++i)
        ASSERT_NEAR(a[i], b[i], 2e-6 * scale) << Kernel::name(t) << " " << w << " i=" << i;
    };
    agree(d1.drho, ref.drho, "drho");
    agree(d1.du, ref.du, "du");
    agree(d1.dw, ref.dw, "dw");
    agree(d1.grad_rho_x, ref.grad_rho_x, "grad_rho_x");
    agree(d1.grad_rho_z, ref.grad_rho_z, "grad_rho_z");
    agree(d1.lambda, ref.lambda, "lambda");
    EXPECT_EQ(d1.drho, d2.drho);  // bitwise, any thread count
    EXPECT_EQ(d1.du, d2.du);
    EXPECT_EQ(d1.dw, d2.dw);
  }
}

TEST(SphSolver, DualSchemeKeepsRestAndMomentumAndTakesSeveralSubSteps) {
  for (KernelType t : kKernels) {
    SolverConfig c = weightless(Scheme::dual, 0.01, t);
    {
      Solver S(c, still_block(c, 0.0, 0.3, 0.0, 0.2));
      for (int s = 0; s < 5; ++s) S.step();
      const Particles& Q = S.particles();
      EXPECT_EQ(max_abs(Q.u), 0.0);
      EXPECT_EQ(max_abs(Q.w), 0.0);
      for (std::size_t i = 0; i < Q.size(); ++i) ASSERT_EQ(Q.rho[i], c.rho0);
      // at rest U_ref = c0/10 bounds the advection step: cfl_advection / (0.1 c0) against
      // cfl_acoustic / c0, so ceil(10 x 0.25 / 0.6) = 5 sub-steps each
      EXPECT_EQ(S.stats().substeps, 25);
      EXPECT_EQ(S.stats().steps, 5);
    }
    c.alpha = 0.1;
    Solver S(c, perturbed_block(c.dx, 30, 20, 5, false));
    const Particles& P = S.particles();
    auto momentum = [&] {
      double mx = 0.0, mz = 0.0, mu = 0.0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        mx += P.m[i] * P.u[i];
        mz += P.m[i] * P.w[i];
        mu += P.m[i] * std::hypot(P.u[i], P.w[i]);
      }
      return std::array<double, 3>{mx, mz, mu};
    };
    for (int s = 0; s < 3; ++s) {
      const auto a = momentum();
      S.step();
      const auto b = momentum();
      EXPECT_LT(std::hypot(b[0] - a[0], b[1] - a[1]), 1e-13 * a[2]) << Kernel::name(t);
    }
    EXPECT_GT(S.stats().substeps, 3 * S.stats().steps);
  }
}

TEST(SphSolver, DualSubStepsKeepTheEnergyOfSoundWherePredictorCorrectorGainsIt) {
  // An acoustic oscillation (a density bump in a block at rest, no gravity, no viscosity,
  // no delta-term) at the dual scheme's sub-step cfl_acoustic = 0.6: its Stormer-Verlet
  // sub-steps keep the energy (kinetic + compressible) bounded; the predictor-corrector
  // (the explicit midpoint rule, whose amplification is > 1 for every oscillation) run at
  // the same dt gains it.
  auto energy_growth = [](Scheme scheme) {
    SolverConfig c = weightless(scheme, 0.02, KernelType::wendland_c2);
    c.c0 = 20.0;
    c.alpha = 0.0;
    c.delta = 0.0;
    c.cfl = 0.6;
    c.cfl_acoustic = 0.6;
    Particles P = still_block(c, -0.3, 0.3, -0.3, 0.3);
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.rho[i] = c.rho0 * (1.0 + 2e-3 * std::exp(-(P.x[i] * P.x[i] + P.z[i] * P.z[i]) / 0.01));
      P.m[i] = P.rho[i] * c.dx * c.dx;
    }
    Solver S(c, std::move(P));
    const Particles& Q = S.particles();
    auto energy = [&] {
      double e = 0.0;
      for (std::size_t i = 0; i < Q.size(); ++i) {
        const double r = Q.rho[i] / c.rho0;
        e += 0.5 * Q.m[i] * (Q.u[i] * Q.u[i] + Q.w[i] * Q.w[i]) +
             Q.m[i] * c.c0 * c.c0 * (std::log(r) + 1.0 / r - 1.0);
      }
      return e;
    };
    const double e0 = energy();
    double e_max = e0;
    while (S.stats().substeps < 400) {
      S.step();
      e_max = std::max(e_max, energy());
    }
    return e_max / e0;
  };
  const double dual = energy_growth(Scheme::dual), paper = energy_growth(Scheme::paper);
  EXPECT_LT(dual, 1.02) << "paper " << paper;
  EXPECT_GT(paper, 1.1) << "dual " << dual;
}

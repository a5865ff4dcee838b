// 3D FNPF (fnpf3d): the operator against a plain reference, the multigrid's fast cycle
// against its plain one, the threaded GMRES against the 2D model's, one and two threads
// to the bit, the degenerate channel against the 2D model, the basin's (1,1) mode against
// linear dispersion, the multigrid preconditioner's iterations on a shoal, an oblique wave
// from a relaxation zone, and a checkpoint round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <complex>
#include <memory>
#include <cmath>
#include <random>

#include <omp.h>

#include "fnpf/gmres.hpp"
#include "fnpf/stencils.hpp"
#include "fnpf/tank.hpp"
#include "fnpf3d/krylov.hpp"
#include "fnpf3d/tank3.hpp"
#include "waves/wave_theory.hpp"

using namespace hywave;
using namespace hywave::fnpf3d;

namespace {

double omega_linear(double k, double h, double g) { return std::sqrt(g * k * std::tanh(k * h)); }

// Plain reference of the discrete 3D operator at one unknown row: every derivative from the
// Fornberg weights, indices mirrored or wrapped by hand, the metric terms from eta and h
// differentiated the same way.
struct ReferenceOperator {
  const Grid3& g;
  const std::vector<double>& h;    // j*nx + i
  const std::vector<double>& eta;  // j*nx + i
  const std::vector<double>& F;    // halo layout: only interior columns are read
  int ix(int q) const { return map_index(q, g.nx, g.periodic_x()); }
  int iy(int q) const { return map_index(q, g.ny, g.periodic_y()); }
  double at(int i, int j, int k) const { return F[static_cast<std::size_t>(g.col(ix(i), iy(j))) * g.nz + k]; }
  double surf(const std::vector<double>& s, int i, int j) const { return s[iy(j) * g.nx + ix(i)]; }
  // d/dsigma (m = 1) or d2/dsigma2 (m = 2) of column (i, j) at level k, the grid's stencil
  double ds(int i, int j, int k, int m) const {
    const auto& st = g.sten()[k];
    const auto& w = m == 1 ? st.d1 : st.d2;
    double s = 0;
    for (std::size_t p = 0; p < w.size(); ++p) s += w[p] * at(i, j, st.start + static_cast<int>(p));
    return s;
  }
  // d^m/dx^m (dir 0) or d^m/dy^m (dir 1) of f(i, j) by the centred weights
  template <class Fn>
  double dh(Fn f, int i, int j, int dir, int m) const {
    const auto w = fnpf::centred_weights(g.a, dir == 0 ? g.dx : g.dy, m);
    double s = 0;
    for (int p = -g.a; p <= g.a; ++p) s += w[p + g.a] * (dir == 0 ? f(i + p, j) : f(i, j + p));
    return s;
  }
  double row(int i, int j, int k) const {
    auto hf = [&](int p, int q) { return surf(h, p, q); };
    auto ef = [&](int p, int q) { return surf(eta, p, q); };
    const double hx = dh(hf, i, j, 0, 1), hy = dh(hf, i, j, 1, 1);
    const double D = eta[j * g.nx + i] + h[j * g.nx + i];
    auto phi_d = [&](int dir, int kk) { return dh([&](int p, int q) { return at(p, q, kk); }, i, j, dir, 1); };
    if (k == 0) return (1 + hx * hx + hy * hy) / D * ds(i, j, 0, 1) + hx * phi_d(0, 0) + hy * phi_d(1, 0);
    const double s = g.sigma()[k];
    const double hxx = dh(hf, i, j, 0, 2), hyy = dh(hf, i, j, 1, 2);
    const double ex = dh(ef, i, j, 0, 1), ey = dh(ef, i, j, 1, 1), exx = dh(ef, i, j, 0, 2), eyy = dh(ef, i, j, 1, 2);
    const double sx = ((1 - s) * hx - s * ex) / D, sy = ((1 - s) * hy - s * ey) / D;
    const double sxx = ((1 - s) * hxx - s * exx - 2 * sx * (hx + ex)) / D;
    const double syy = ((1 - s) * hyy - s * eyy - 2 * sy * (hy + ey)) / D;
    auto f_at = [&](int kk) { return [&, kk](int p, int q) { return at(p, q, kk); }; };
    auto fs_at = [&](int p, int q) { return ds(p, q, k, 1); };
    return dh(f_at(k), i, j, 0, 2) + dh(f_at(k), i, j, 1, 2) + 2 * sx * dh(fs_at, i, j, 0, 1) +
           2 * sy * dh(fs_at, i, j, 1, 1) + (sx * sx + sy * sy + 1 / (D * D)) * ds(i, j, k, 2) +
           (sxx + syy) * ds(i, j, k, 1);
  }
};

Tank3Config base_config(int nx, int ny, int nz, double Lx, double Ly) {
  Tank3Config c;
  c.x_min = 0, c.x_max = Lx, c.nx = nx;
  c.y_min = 0, c.y_max = Ly, c.ny = ny;
  c.nz = nz;
  return c;
}

}  // namespace

// The matrix-free operator (laplace3.cpp's hot loop) against the plain reference on a
// random field, under a wavy surface over a shoal, walls in x and periodic in y.
TEST(Fnpf3Operator, MatchesPlainReference) {
  Tank3Config c = base_config(13, 12, 7, 2.0, 1.8);
  c.y_sides = Side::periodic;
  c.order = 4;
  c.clustered = true;
  auto depth = [](double x, double y) {
    return 1.0 - 0.3 * std::exp(-4 * (x - 1) * (x - 1)) * (1 + 0.2 * std::sin(2 * M_PI * y / 1.8));
  };
  Tank3 tank(c, depth);
  const Grid3& g = tank.grid();
  std::vector<double> eta(g.surface_nodes());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      eta[j * g.nx + i] = 0.05 * std::cos(M_PI * g.x(i) / 2.0) * std::cos(2 * M_PI * g.y(j) / 1.8 + 0.3);
  Laplace3& L = const_cast<Laplace3&>(tank.solver());
  L.set_surface(eta.data());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> F(static_cast<std::size_t>(g.columns()) * g.nz), y;
  for (double& v : F) v = U(rng);
  L.apply_full(F, y);
  ReferenceOperator ref{g, tank.depth(), eta, F};
  double err = 0, scale = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (int k = 0; k < g.nz - 1; ++k) {
        const double r = ref.row(i, j, k);
        err = std::max(err, std::abs(r - y[(j * g.nx + i) * (g.nz - 1) + k]));
        scale = std::max(scale, std::abs(r));
      }
  EXPECT_LT(err, 1e-12 * scale) << "max difference " << err << " of " << scale;
}

// The multigrid's stencil loops against the assembled (triplet) matrix of each level.
TEST(Fnpf3Multigrid, LevelOperatorsMatchAssembledMatrix) {
  Tank3Config c = base_config(17, 16, 6, 3.0, 2.8);
  c.y_sides = Side::periodic;
  Tank3 tank(c, [](double x, double y) { return 0.8 - 0.2 * std::exp(-(x - 1.5) * (x - 1.5) - (y - 1.4) * (y - 1.4)); });
  const Multigrid& mg = tank.solver().preconditioner();
  ASSERT_GE(mg.levels(), 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int l = 0; l < mg.levels(); ++l) {
    const int n = mg.level_nx(l) * mg.level_ny(l) * (c.nz - 1);
    Eigen::VectorXd x(n);
    for (int q = 0; q < n; ++q) x[q] = U(rng);
    std::vector<double> y(n);
    mg.apply(l, x.data(), y.data());
    const Eigen::VectorXd yr = mg.matrix(l) * x;
    double err = 0;
    for (int q = 0; q < n; ++q) err = std::max(err, std::abs(y[q] - yr[q]));
    EXPECT_LT(err, 1e-10 * yr.cwiseAbs().maxCoeff()) << "level " << l;
  }
}

namespace {
// z = M^-1 r of one V-cycle, r random, over a shoal under a wavy surface
std::vector<double> vcycle_of(const Grid3& g, bool reference, std::uint32_t seed) {
  ColumnGeometry geo;
  const int ns = g.surface_nodes();
  for (auto* v : {&geo.D, &geo.hx, &geo.hy, &geo.hxx, &geo.hyy, &geo.ex, &geo.ey, &geo.exx, &geo.eyy}) v->assign(ns, 0.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int n = j * g.nx + i;
      const double x = g.x(i), y = g.y(j);
      geo.D[n] = 0.8 - 0.2 * std::exp(-(x - 1.5) * (x - 1.5) - (y - 1.4) * (y - 1.4)) + 0.03 * std::cos(2 * x) * std::cos(y);
      geo.hx[n] = 0.1 * std::sin(x), geo.hy[n] = -0.05 * std::cos(y), geo.ex[n] = 0.02 * std::sin(2 * x + y);
      geo.hxx[n] = 0.1 * std::cos(x), geo.eyy[n] = -0.01 * std::cos(y);
    }
  MultigridSettings s;
  s.reference_cycle = reference;
  Multigrid mg(g, geo, s);
  const int n = ns * (g.nz - 1);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> r(n), z(n);
  for (double& v : r) v = U(rng);
  mg.precondition(r.data(), z.data());
  return z;
}
}  // namespace

// The V-cycle's two shortcuts (no clearing before the first sweep, the residual at one
// colour) against the plain cycle, walls and periodic lines (even and odd), to round-off.
TEST(Fnpf3Multigrid, FastCycleMatchesPlainCycle) {
  for (int ny : {16, 17}) {
    for (Side ys : {Side::wall, Side::periodic}) {
      const int nyn = ys == Side::wall ? ny + 1 : ny;
      Grid3 g(0, 3.0, 17, Side::wall, 0, 2.8, nyn, ys, 7, 6, true, 1.5);
      const std::vector<double> a = vcycle_of(g, false, 5), b = vcycle_of(g, true, 5);
      double err = 0, scale = 0;
      for (std::size_t q = 0; q < a.size(); ++q) err = std::max(err, std::abs(a[q] - b[q])), scale = std::max(scale, std::abs(b[q]));
      EXPECT_LT(err, 1e-12 * scale) << "ny = " << nyn << (ys == Side::wall ? " walls" : " periodic");
    }
  }
}

// The threaded GMRES (fixed-order block sums, fused Gram-Schmidt) against the 2D model's
// plain one on a nonsymmetric system of 5e4 unknowns, preconditioned by Jacobi.
TEST(Fnpf3Gmres, ParallelGmresMatchesPlainGmres) {
  const int n = 50000;
  std::vector<double> b(n);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-1, 1);
  for (double& v : b) v = U(rng);
  auto A = [n](const double* in, double* out) {  // 4 u_i - u_{i-1} - 2 u_{i+1} + u_{i+7}/2
    for (int i = 0; i < n; ++i)
      out[i] = (4.0 + 0.001 * (i % 13)) * in[i] - (i > 0 ? in[i - 1] : 0.0) - 2.0 * (i + 1 < n ? in[i + 1] : 0.0) +
               0.5 * (i + 7 < n ? in[i + 7] : 0.0);
  };
  auto M = [n](const double* in, double* out) {
    for (int i = 0; i < n; ++i) out[i] = in[i] / (4.0 + 0.001 * (i % 13));
  };
  std::vector<double> x1(n, 0.0), x2(n, 0.0);
  fnpf::Gmres plain(n, 30);
  ParallelGmres fast(n, 30);
  const fnpf::GmresResult r1 = plain.solve(A, M, b, x1, 1e-12, 200);
  const fnpf::GmresResult r2 = fast.solve(A, M, b, x2, 1e-12, 200);
  EXPECT_TRUE(r1.converged && r2.converged);
  EXPECT_EQ(r1.iterations, r2.iterations);
  double err = 0, scale = 0;
  for (int i = 0; i < n; ++i) err = std::max(err, std::abs(x1[i] - x2[i])), scale = std::max(scale, std::abs(x1[i]));
  EXPECT_LT(err, 1e-11 * scale);
}

// The OpenMP loops: a nonlinear standing wave over a shoal on one and on two threads
// gives the same surface to the bit (every reduction is summed in a fixed order). The grid
// is large enough (2e4 unknowns) for every threaded loop to take its team.
TEST(Fnpf3Threads, OneAndTwoThreadsGiveTheSameBits) {
  auto run = [](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    Tank3Config c = base_config(49, 50, 9, 6.0, 6.0);
    c.y_sides = Side::periodic;
    Tank3 tank(c, [](double x, double y) { return 1.0 - 0.4 * std::exp(-((x - 3) * (x - 3) + (y - 3) * (y - 3))); });
    const Grid3& g = tank.grid();
    std::vector<double> eta(g.surface_nodes()), phi(g.surface_nodes(), 0.0);
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) eta[j * g.nx + i] = 0.08 * std::cos(M_PI * g.x(i) / 3.0) * std::cos(M_PI * g.y(j) / 3.0);
    tank.set_state(eta, phi);
    for (int n = 0; n < 4; ++n) tank.step(n * 0.05, 0.05);
    const Velocity3 v = tank.velocity_at(2.2, 1.3, -0.3);
    omp_set_num_threads(saved);
    std::vector<double> out = tank.eta();
    out.insert(out.end(), tank.phi_s().begin(), tank.phi_s().end());
    out.push_back(v.u), out.push_back(v.v), out.push_back(v.w);
    return out;
  };
  const std::vector<double> one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  std::size_t differ = 0;
  for (std::size_t q = 0; q < one.size(); ++q) differ += one[q] != two[q];
  EXPECT_EQ(differ, 0u) << "of " << one.size() << " values";
}

// A channel with walls at y_min and y_max and a y-independent state (a nonlinear Gaussian
// hump over a shoal in x) is the 2D problem: the 3D model must reproduce fnpf::Tank on the
// same x-sigma grid to the solvers' tolerance (the discretisations are the same; what
// differs is round-off and the two preconditioners' GMRES iterates).
TEST(Fnpf3Degenerate, ChannelEqualsTwoDTank) {
  const double Lx = 4.0, g = 9.81, dt = 0.02;
  const int nx = 41, nz = 8, steps = 50;
  auto h2 = [](double x) { return 1.0 - 0.3 * std::exp(-std::pow((x - 2.0) / 0.6, 2)); };
  fnpf::TankConfig c2;
  c2.x_min = 0, c2.x_max = Lx, c2.nx = nx, c2.nz = nz, c2.order = 6, c2.gravity = g;
  c2.solver.tolerance = 1e-13;
  c2.solver.max_iterations = 100;
  fnpf::Tank t2(c2, h2, 0.0);
  Tank3Config c3 = base_config(nx, 7, nz, Lx, 0.6);
  c3.gravity = g;
  c3.solver = c2.solver;
  Tank3 t3(c3, [&](double x, double) { return h2(x); });
  std::vector<double> eta2(nx), phi2(nx, 0.0), eta3(nx * 7), phi3(nx * 7, 0.0);
  for (int i = 0; i < nx; ++i) eta2[i] = 0.1 * std::exp(-std::pow((t2.grid().x(i) - 1.5) / 0.4, 2));
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < nx; ++i) eta3[j * nx + i] = eta2[i];
  t2.set_state(eta2, phi2);
  t3.set_state(eta3, phi3);
  double t = 0;
  for (int n = 0; n < steps; ++n, t += dt) {
    t2.step(t, dt);
    t3.step(t, dt);
  }
  double de = 0, dp = 0, emax = 0, pmax = 0;
  for (int j = 0; j < 7; ++j)
    for (int i = 0; i < nx; ++i) {
      de = std::max(de, std::abs(t3.eta()[j * nx + i] - t2.eta()[i]));
      dp = std::max(dp, std::abs(t3.phi_s()[j * nx + i] - t2.phi_s()[i]));
      emax = std::max(emax, std::abs(t2.eta()[i]));
      pmax = std::max(pmax, std::abs(t2.phi_s()[i]));
    }
  std::printf("degenerate channel after %d steps: |d eta| = %.3e (max eta %.3e), |d phi_s| = %.3e (max %.3e)\n",
              steps, de, emax, dp, pmax);
  EXPECT_GT(emax, 0.02);  // the hump has moved and is still there
  EXPECT_LT(de, 1e-9);
  EXPECT_LT(dp, 1e-9);
}

// The (1,1) mode of a square walled basin, eta = A cos(pi x/L) cos(pi y/L): period of
// linear theory, omega^2 = g k tanh(k h) with k = pi sqrt(2)/L, within 1e-4; the volume
// is conserved to round-off.
TEST(Fnpf3Basin, Mode11PeriodWithinOneInTenThousand) {
  const double h = 1.0, g = 9.81, L = M_PI * std::sqrt(2.0);  // k h = 1
  const double k = M_PI * std::sqrt(2.0) / L, T = 2 * M_PI / omega_linear(k, h, g);
  const int n = 17, per_period = 160;
  Tank3Config c = base_config(n, n, 10, L, L);
  c.gravity = g;
  c.solver.tolerance = 1e-12;
  Tank3 tank(c, [h](double, double) { return h; });
  const Grid3& gr = tank.grid();
  const double A = 1e-4 * h;
  std::vector<double> eta(n * n), phi(n * n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) eta[j * n + i] = A * std::cos(M_PI * gr.x(i) / L) * std::cos(M_PI * gr.y(j) / L);
  tank.set_state(eta, phi);
  const double v0 = tank.volume(), dt = T / per_period;
  double t = 0, prev = tank.eta()[0];
  std::vector<double> down;  // eta(0, 0) starts at a crest
  for (int s = 0; s < 2 * per_period + 10; ++s) {
    tank.step(t, dt);
    t += dt;
    const double e = tank.eta()[0];
    if (prev > 0 && e <= 0) down.push_back(t - dt + dt * prev / (prev - e));
    prev = e;
  }
  ASSERT_GE(down.size(), 2u);
  const double Tnum = (down.back() - down.front()) / (down.size() - 1);
  std::printf("basin (1,1): period error %.3e, GMRES %.2f its/solve, volume drift %.2e\n", (Tnum - T) / T,
              double(tank.solver_stats().iterations) / tank.solver_stats().solves, tank.volume() - v0);
  EXPECT_LT(std::abs(Tnum - T) / T, 1e-4);
  EXPECT_LT(std::abs(tank.volume() - v0), 1e-12 * v0);
}

namespace {
// GMRES iterations of one solve from a zero guess over a Gaussian shoal (h from 1 m to
// 0.4 m), a wavy surface, nz = 9, walls: m x m cells over 8 m x 8 m.
int shoal_iterations(int m, int& levels, bool& converged) {
  Tank3Config c = base_config(m + 1, m + 1, 9, 8.0, 8.0);
  Tank3 tank(c, [](double x, double y) {
    return 1.0 - 0.6 * std::exp(-((x - 4) * (x - 4) + (y - 4) * (y - 4)) / (1.5 * 1.5));
  });
  const Grid3& g = tank.grid();
  std::vector<double> eta(g.surface_nodes()), phi(g.surface_nodes());
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      eta[j * g.nx + i] = 0.05 * std::cos(2 * M_PI * g.x(i) / 4) * std::cos(2 * M_PI * g.y(j) / 8);
      phi[j * g.nx + i] = 0.2 * std::sin(2 * M_PI * g.x(i) / 4 + 0.5) * std::cos(2 * M_PI * g.y(j) / 4);
    }
  tank.set_state(eta, phi);  // the solve, from Phi = 0
  levels = tank.solver().preconditioner().levels();
  converged = tank.solver().last_residual() <= c.solver.tolerance;
  return tank.solver().last_iterations();
}
}  // namespace

// The multigrid-preconditioned GMRES converges on a 3D bathymetry in few iterations, and
// about as many on a grid twice as fine (the preconditioner scales).
TEST(Fnpf3Multigrid, ShoalIterationsFlatUnderRefinement) {
  int lev[2];
  bool conv[2];
  const int coarse = shoal_iterations(32, lev[0], conv[0]), fine = shoal_iterations(64, lev[1], conv[1]);
  std::printf("shoal: 33^2 x 9 -> %d iterations (%d levels), 65^2 x 9 -> %d (%d levels)\n", coarse,
              lev[0], fine, lev[1]);
  EXPECT_TRUE(conv[0] && conv[1]);
  EXPECT_GE(lev[1], 4);
  EXPECT_LE(fine, 15);
  EXPECT_LE(std::abs(fine - coarse), 3);
}

namespace {
struct ObliqueResult {
  double theta_deg, height, ky_expected, kx_expected;
};
// A linear wave of height H at theta = 30 degrees from a generation zone over [0, 1.5 L] of
// a channel 5.5 L long, periodic in y (width L/sin theta: one crest spacing in y), absorbed
// over [3.5 L, 5.5 L]. Over the last period the complex amplitude
// Z = (2/T) int eta exp(i omega t) dt of every node in x in [2 L, 3 L]: the phase gradient
// the wave vector, a two-wave fit the incident height.
ObliqueResult oblique_wave(int per_L, int nz, int periods, int per_period) {
  const double h = 0.5, g = 9.81, T = 1.0, H = 0.01, theta = M_PI / 6;
  const double omega = 2 * M_PI / T, k = waves::wavenumber(omega, h, g), L = 2 * M_PI / k;
  Tank3Config c = base_config(11 * per_L / 2 + 1, 2 * per_L, nz, 5.5 * L, 2 * L);
  c.y_sides = Side::periodic;
  c.gravity = g;
  Tank3 tank(c, [h](double, double) { return h; });
  Zone3 gen;
  gen.x_min = 0, gen.x_max = 1.5 * L, gen.kind = fnpf::ZoneKind::generate, gen.interior_at_max = true;
  gen.target = airy_target(H, T, theta, h, g, 2 * T);
  tank.add_zone(gen);
  Zone3 abs;
  abs.x_min = 3.5 * L, abs.x_max = 5.5 * L, abs.kind = fnpf::ZoneKind::absorb, abs.interior_at_max = false;
  abs.beta = 2.0, abs.tau = T / 10;
  tank.add_zone(abs);
  const Grid3& gr = tank.grid();
  const int ns = gr.surface_nodes();
  tank.set_state(std::vector<double>(ns, 0.0), std::vector<double>(ns, 0.0));
  const double dt = T / per_period;
  std::vector<std::complex<double>> Z(ns);
  double t = 0;
  for (int n = 0; n < periods * per_period; ++n) {
    tank.step(t, dt);
    t += dt;
    if (n >= (periods - 1) * per_period)
      for (int q = 0; q < ns; ++q) Z[q] += tank.eta()[q] * std::exp(std::complex<double>(0, omega * t)) * (2.0 / per_period);
  }
  double amp = 0, kx = 0, ky = 0;
  int count = 0;
  for (int j = 0; j < gr.ny; ++j)
    for (int i = 0; i < gr.nx - 1; ++i) {
      if (gr.x(i) < 2 * L || gr.x(i) > 3 * L) continue;
      const int q = j * gr.nx + i, qy = ((j + 1) % gr.ny) * gr.nx + i;
      amp += std::abs(Z[q]);
      kx += std::arg(Z[q + 1] / Z[q]) / gr.dx;  // Z ~ A exp(i (kx x + ky y))
      ky += std::arg(Z[qy] / Z[q]) / gr.dy;
      ++count;
    }
  amp /= count, kx /= count, ky /= count;
  // the incident height without the absorber's small reflection: least squares of the
  // y-demodulated profile Zbar(x) = A_i exp(i kx x) + A_r exp(-i kx x)
  using C = std::complex<double>;
  C m11 = 0, m12 = 0, m22 = 0, r1 = 0, r2 = 0;
  for (int i = 0; i < gr.nx; ++i) {
    if (gr.x(i) < 2 * L || gr.x(i) > 3 * L) continue;
    C zbar = 0;
    for (int j = 0; j < gr.ny; ++j) zbar += Z[j * gr.nx + i] * std::exp(C(0, -ky * gr.y(j))) / double(gr.ny);
    const C e1 = std::exp(C(0, kx * gr.x(i))), e2 = std::conj(e1);
    m11 += std::conj(e1) * e1, m12 += std::conj(e1) * e2, m22 += std::conj(e2) * e2;
    r1 += std::conj(e1) * zbar, r2 += std::conj(e2) * zbar;
  }
  const C A_i = (r1 * m22 - m12 * r2) / (m11 * m22 - m12 * std::conj(m12));
  return {std::atan2(ky, kx) * 180 / M_PI, 2 * std::abs(A_i) / H, k * std::sin(theta), k * std::cos(theta)};
}
}  // namespace

// A relaxation zone generates an oblique (30 degree) wave: direction within 1 % and
// height within 2 % of theory half a wavelength past the zone, on a coarse grid (10 nodes
// per wavelength in x and y, 8 sigma levels; bench/bench_fnpf3d.cpp 'oblique' runs a longer
// channel, finer and longer).
TEST(Fnpf3Oblique, GenerationZoneMakesThirtyDegreeWave) {
  const ObliqueResult r = oblique_wave(10, 8, 9, 20);
  std::printf("oblique wave: direction %.3f deg, height %.4f of theory\n", r.theta_deg, r.height);
  EXPECT_NEAR(r.theta_deg, 30.0, 0.3);
  EXPECT_NEAR(r.height, 1.0, 0.02);
}

// A checkpoint taken after some steps and loaded into a new tank takes the same next
// steps to the bit.
TEST(Fnpf3Checkpoint, ResumedRunTakesTheSameSteps) {
  const double L = 2.0, dt = 0.03;
  auto make = [&] {
    Tank3Config c = base_config(13, 9, 6, L, 1.5);
    c.y_sides = Side::wall;
    return std::make_unique<Tank3>(c, [](double x, double y) { return 0.6 + 0.05 * std::cos(M_PI * x / 2) * std::cos(M_PI * y / 1.5); });
  };
  auto a = make();
  const Grid3& g = a->grid();
  std::vector<double> eta(g.surface_nodes()), phi(g.surface_nodes(), 0.0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) eta[j * g.nx + i] = 0.05 * std::exp(-4 * std::pow(g.x(i) - 0.7, 2) - 4 * std::pow(g.y(j) - 0.6, 2));
  a->set_state(eta, phi);
  double t = 0;
  for (int n = 0; n < 5; ++n, t += dt) a->step(t, dt);
  Archive out = Archive::for_saving();
  a->serialize(out);
  auto b = make();
  Archive in = Archive::for_loading(out.bytes());
  b->serialize(in);
  EXPECT_TRUE(in.at_end());
  for (int n = 0; n < 5; ++n, t += dt) a->step(t, dt), b->step(t, dt);
  EXPECT_EQ(a->eta(), b->eta());
  EXPECT_EQ(a->phi_s(), b->phi_s());
  const Velocity3 va = a->velocity_at(1.1, 0.7, -0.2), vb = b->velocity_at(1.1, 0.7, -0.2);
  EXPECT_EQ(va.u, vb.u);
  EXPECT_EQ(va.w, vb.w);
}

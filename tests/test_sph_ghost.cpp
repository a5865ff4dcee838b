// Fixed ghost particles: placement, interpolation at mirror nodes (linear MLS exact for
// linear fields), hydrostatic correction, free slip, and full kernel support at walls.
#include <gtest/gtest.h>

#include <cmath>

#include "sph/cell_list.hpp"
#include "sph/ghost_boundary.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/rhs.hpp"

using namespace hywave::sph;

namespace {

struct Tank {
  GhostBoundary ghosts;
  Particles P;
  Kernel K;
};

// A rectangular tank 1 m long, water 0.5 m deep (bed at z = -0.5), dx = 0.02.
Tank make_tank(const std::vector<std::array<double, 2>>& bed = {{0.0, -0.5}, {1.0, -0.5}},
               bool mls = false) {
  const double dx = 0.02;
  Kernel K(KernelType::gaussian, 1.33 * dx);
  WallGeometry geo;
  geo.bed = bed;
  geo.x_left = 0.0;
  geo.x_right = 1.0;
  geo.z_top = 0.3;
  GhostSettings s;
  s.dx = dx;
  s.support = K.support();
  s.fluid.c0 = 25.0;
  s.mls = mls;
  s.x_origin = 0.0;
  s.z_origin = -0.5;
  Tank t{GhostBoundary(geo, s), Particles{}, K};
  for (const auto& p : t.ghosts.fluid_lattice(0.0))
    t.P.add(p[0], p[1], 0.0, 0.0, 1000.0, 1000.0 * dx * dx, Kind::fluid);
  t.ghosts.create(t.P);
  return t;
}

}  // namespace

TEST(GhostBoundary, GhostsFillTheKernelSupportInsideTheSolid) {
  Tank t = make_tank();
  std::size_t fluid = 0, ghost = 0;
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    const double sd = t.ghosts.signed_distance(t.P.x[i], t.P.z[i]);
    if (t.P.kind[i] == Kind::ghost) {
      ++ghost;
      EXPECT_LT(sd, 0.0);
      EXPECT_GE(sd, -t.K.support());
    } else {
      ++fluid;
      EXPECT_GE(sd, 0.5 * 0.02 - 1e-12);
    }
  }
  EXPECT_EQ(fluid, 50u * 25u);  // 1 m x 0.5 m at dx = 0.02
  // Shepard sum of fluid + ghosts is complete next to the walls (no kernel truncation)
  CellList cells(t.K.support());
  cells.build(t.P.x.data(), t.P.z.data(), t.P.size());
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    if (t.P.kind[i] != Kind::fluid || t.P.z[i] > -0.2) continue;  // away from the free surface
    double s = 0.0;
    cells.for_each_near(t.P.x[i], t.P.z[i], [&](std::size_t j) {
      const double dx = t.P.x[j] - t.P.x[i], dz = t.P.z[j] - t.P.z[i];
      s += t.K.W(dx * dx + dz * dz) * t.P.m[j] / t.P.rho[j];
    });
    EXPECT_NEAR(s, 1.0, 2e-3) << "at (" << t.P.x[i] << ", " << t.P.z[i] << ")";
  }
}

TEST(GhostBoundary, LinearFieldsAreReproducedAtTheNodesWithMls) {
  Tank t = make_tank({{0.0, -0.5}, {1.0, -0.5}}, true);
  auto p_of = [](double x, double z) { return 500.0 + 30.0 * x - 9810.0 * z; };
  auto u_of = [](double x, double z) { return 0.3 + 0.2 * x - 0.1 * z; };
  auto w_of = [](double x, double z) { return -0.05 + 0.4 * x + 0.2 * z; };
  for (std::size_t i = 0; i < t.P.size(); ++i)
    if (t.P.kind[i] == Kind::fluid) {
      t.P.p[i] = p_of(t.P.x[i], t.P.z[i]);
      t.P.u[i] = u_of(t.P.x[i], t.P.z[i]);
      t.P.w[i] = w_of(t.P.x[i], t.P.z[i]);
    }
  CellList cells(t.K.support());
  cells.build(t.P.x.data(), t.P.z.data(), t.P.size());
  t.ghosts.update(t.P, cells, t.K);
  int checked = 0;
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    if (t.P.kind[i] != Kind::ghost) continue;
    const double x = t.P.x[i], z = t.P.z[i];
    // ghosts under the bed, away from the side walls: node = (x, -1 - z), normal (0, 1)
    if (x < 0.1 || x > 0.9 || z > -0.5) continue;
    const double zn = -1.0 - z;
    const double p_expected = p_of(x, zn) + 1000.0 * (-9.81) * (z - zn);
    EXPECT_NEAR(t.P.p[i], p_expected, 1e-6 * std::abs(p_expected) + 1e-6) << x << " " << z;
    EXPECT_NEAR(t.P.u[i], u_of(x, zn), 1e-9);   // free slip: tangential kept
    EXPECT_NEAR(t.P.w[i], -w_of(x, zn), 1e-9);  // normal mirrored
    EXPECT_NEAR(t.P.rho[i], 1000.0 + t.P.p[i] / (25.0 * 25.0), 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(GhostBoundary, SlopedBedAndBarGhostsMirrorIntoTheFluid) {
  // the submerged-bar profile scaled into the tank: slopes, a crest and corners
  Tank t = make_tank({{0.0, -0.5}, {0.3, -0.5}, {0.5, -0.3}, {0.6, -0.3}, {0.8, -0.5}, {1.0, -0.5}});
  int n = 0;
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    if (t.P.kind[i] != Kind::ghost) continue;
    ++n;
    EXPECT_TRUE(t.ghosts.in_solid(t.P.x[i], t.P.z[i]));
  }
  EXPECT_GT(n, 200);
  // every node lies in the fluid: check through the free-slip reflection of a uniform flow
  // along x: each ghost keeps the component tangential to its wall and reverses the normal
  // one (whose size is carried linearly from zero at the wall, so not compared; the normal
  // n, into the fluid, from the gradient of the signed distance: at a corner it points
  // from the corner, like the point reflection)
  for (std::size_t i = 0; i < t.P.size(); ++i)
    if (t.P.kind[i] == Kind::fluid) t.P.u[i] = 1.0;
  CellList cells(t.K.support());
  cells.build(t.P.x.data(), t.P.z.data(), t.P.size());
  t.ghosts.update(t.P, cells, t.K);
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    if (t.P.kind[i] != Kind::ghost) continue;
    const double x = t.P.x[i], z = t.P.z[i], e = 1e-6;
    if (x <= 0.05 || x >= 0.95) continue;
    // a ghost on the wall itself (here (0.73, -0.43), on the 45-degree slope up to
    // round-off) is its own node: its normal comes from round-off and its normal velocity
    // is zero (distance 0), so it has no mirror to check
    if (t.ghosts.signed_distance(x, z) > -1e-9) continue;
    double nx = (t.ghosts.signed_distance(x + e, z) - t.ghosts.signed_distance(x - e, z)) / (2 * e);
    double nz = (t.ghosts.signed_distance(x, z + e) - t.ghosts.signed_distance(x, z - e)) / (2 * e);
    const double len = std::hypot(nx, nz);
    nx /= len, nz /= len;
    const double vn_fluid = nx, vn_ghost = t.P.u[i] * nx + t.P.w[i] * nz;  // fluid: (1, 0)
    EXPECT_NEAR(t.P.u[i] - vn_ghost * nx, 1.0 - vn_fluid * nx, 0.05) << x << " " << z;
    EXPECT_NEAR(t.P.w[i] - vn_ghost * nz, -vn_fluid * nz, 0.05) << x << " " << z;
    EXPECT_LE(vn_ghost * vn_fluid, 1e-12) << x << " " << z;  // normal component reversed
  }
}

TEST(GhostBoundary, CachedNodeListsMatchAFreshScanAfterSmallMotion) {
  // The node neighbour lists are kept between cell-list builds (support + skin wide
  // cells): after every fluid particle moved by less than skin/2 the ghosts must get the
  // values that a freshly built cell list gives (the plain reference).
  const double skin = 0.1 * 1.33 * 0.02;
  auto fill = [](Tank& t) {
    for (std::size_t i = 0; i < t.P.size(); ++i)
      if (t.P.kind[i] == Kind::fluid) {
        t.P.p[i] = 1000.0 * 9.81 * (-t.P.z[i]) + 40.0 * std::sin(7.0 * t.P.x[i]);
        t.P.u[i] = 0.1 * std::cos(3.0 * t.P.x[i]);
        t.P.w[i] = 0.05 * std::sin(5.0 * t.P.z[i]);
        t.P.rho[i] = 1000.0 + t.P.p[i] / (25.0 * 25.0);
      }
  };
  for (bool mls : {false, true}) {
    Tank cached = make_tank({{0.0, -0.5}, {1.0, -0.5}}, mls);
    // off the lattice (deterministic pseudo-random shifts up to 0.1 dx), so that distances
    // to the nodes are spread and some particles cross the support during the motion
    std::uint32_t seed = 12345u;
    auto rnd = [&seed] { seed = seed * 1664525u + 1013904223u; return seed / 4294967296.0 - 0.5; };
    for (std::size_t i = 0; i < cached.P.size(); ++i)
      if (cached.P.kind[i] == Kind::fluid) {
        cached.P.x[i] += 0.2 * 0.02 * rnd();
        cached.P.z[i] += 0.2 * 0.02 * rnd();
      }
    fill(cached);
    CellList cells(cached.K.support() + skin);
    cells.build(cached.P.x.data(), cached.P.z.data(), cached.P.size());
    cached.ghosts.update(cached.P, cells, cached.K);  // builds the node lists
    // move the fluid by just under skin/2, alternating directions
    for (std::size_t i = 0; i < cached.P.size(); ++i)
      if (cached.P.kind[i] == Kind::fluid) {
        const double a = 0.49 * skin * ((i % 3 == 0) ? 1.0 : -1.0);
        cached.P.x[i] += a * 0.6;
        cached.P.z[i] += a * 0.8;
      }
    Tank fresh = cached;  // same particles, same ghost boundary
    cached.ghosts.update(cached.P, cells, cached.K);  // stale cells, cached lists
    CellList cells2(fresh.K.support() + skin);
    cells2.build(fresh.P.x.data(), fresh.P.z.data(), fresh.P.size());
    fresh.ghosts.update(fresh.P, cells2, fresh.K);
    for (std::size_t i = 0; i < cached.P.size(); ++i) {
      if (cached.P.kind[i] != Kind::ghost) continue;
      ASSERT_NEAR(cached.P.p[i], fresh.P.p[i], 1e-9 * (1.0 + std::abs(fresh.P.p[i]))) << i;
      ASSERT_NEAR(cached.P.u[i], fresh.P.u[i], 1e-12) << i;
      ASSERT_NEAR(cached.P.w[i], fresh.P.w[i], 1e-12) << i;
    }
  }
}

TEST(GhostBoundary, FrozenStencilGivesTheLiveInterpolationWhereItWasFrozen) {
  // The dual scheme freezes each node's Shepard stencil once per advection step; at the
  // positions it was frozen for, it must give what the live interpolation gives (a bar
  // bed, so that sloped walls and corners are in), with disturbed fluid values.
  Tank a = make_tank({{0.0, -0.5}, {0.4, -0.5}, {0.6, -0.3}, {1.0, -0.3}});
  for (std::size_t i = 0; i < a.P.size(); ++i) {
    if (a.P.kind[i] == Kind::ghost) continue;
    a.P.u[i] = 0.1 * std::sin(7.0 * a.P.x[i]);
    a.P.w[i] = 0.05 * std::cos(5.0 * a.P.z[i]);
    a.P.rho[i] = 1000.0 + 2.0 * std::sin(3.0 * a.P.x[i] + a.P.z[i]);
    a.P.p[i] = 625.0 * (a.P.rho[i] - 1000.0);
  }
  Tank b = a;
  CellList cells(a.K.support() + 0.3 * a.K.h());
  cells.build(a.P.x.data(), a.P.z.data(), a.P.size());
  a.ghosts.update(a.P, cells, a.K);  // live
  b.ghosts.freeze(b.P, cells, b.K);
  b.ghosts.update(b.P, cells, b.K);  // frozen
  std::size_t ghosts = 0;
  for (std::size_t i = 0; i < a.P.size(); ++i) {
    if (a.P.kind[i] != Kind::ghost) continue;
    ++ghosts;
    ASSERT_NEAR(a.P.p[i], b.P.p[i], 1e-9 * (1.0 + std::abs(a.P.p[i]))) << i;
    ASSERT_NEAR(a.P.u[i], b.P.u[i], 1e-12) << i;
    ASSERT_NEAR(a.P.w[i], b.P.w[i], 1e-12) << i;
    ASSERT_NEAR(a.P.rho[i], b.P.rho[i], 1e-9) << i;
  }
  EXPECT_GT(ghosts, 100u);
  // a new cell-list build (the next advection step) is not the frozen one: live again
  CellList next(a.K.support() + 0.3 * a.K.h());
  next.build(b.P.x.data(), b.P.z.data(), b.P.size());
  for (std::size_t i = 0; i < b.P.size(); ++i)
    if (b.P.kind[i] != Kind::ghost) b.P.p[i] += 10.0;
  b.ghosts.update(b.P, next, b.K);
  a.ghosts.update(a.P, cells, a.K);
  for (std::size_t i = 0; i < a.P.size(); ++i)
    if (a.P.kind[i] == Kind::ghost && a.P.p[i] > 100.0) {
      ASSERT_GT(b.P.p[i], a.P.p[i] + 5.0) << i;  // the new fluid pressure is seen
      break;
    }
}

// The hydrostatic lattice is at rest next to the walls, corners included: the bed layer's
// pressure force balances gravity. The ghosts' volumes must stay dx^2 at depth (their
// mass follows their density, ghost_boundary.hpp); with m = rho0 dx^2 they count
// 1/(1 + g d/c0^2) of their cells, and the pressure of the bed's and walls' ghosts no
// longer cancels the fluid's own: the corner particle then accelerates by 1.3 m/s^2.
TEST(GhostBoundary, HydrostaticLatticeIsInEquilibriumDownToTheCorners) {
  Tank t = make_tank();
  const double c0 = 25.0, rho0 = 1000.0, g = 9.81, dx = 0.02;
  for (std::size_t i = 0; i < t.P.size(); ++i)
    if (t.P.kind[i] == Kind::fluid) {  // exact hydrostatic column (add_fluid_block)
      t.P.rho[i] = rho0 * std::exp(g * (0.0 - t.P.z[i]) / (c0 * c0));
      t.P.m[i] = t.P.rho[i] * dx * dx;
      t.P.p[i] = c0 * c0 * (t.P.rho[i] - rho0);
    }
  CellList cells(t.K.support());
  cells.build(t.P.x.data(), t.P.z.data(), t.P.size());
  t.ghosts.update(t.P, cells, t.K);
  RhsParams prm;
  prm.rho0 = rho0, prm.c0 = c0, prm.h = t.K.h(), prm.gz = -g;
  Derivatives D;
  rhs_reference(t.P, t.K, prm, D);
  double a_corner = 0.0, a_bed = 0.0;
  int layer = 0;
  for (std::size_t i = 0; i < t.P.size(); ++i) {
    if (t.P.kind[i] != Kind::fluid || t.P.z[i] > -0.5 + 3 * dx) continue;  // 3 bed rows
    const double a = std::hypot(D.du[i], D.dw[i]);
    const bool corner = t.P.x[i] < 3 * dx || t.P.x[i] > 1.0 - 3 * dx;
    (corner ? a_corner : a_bed) = std::max(corner ? a_corner : a_bed, a);
    ++layer;
  }
  EXPECT_EQ(layer, 150);
  EXPECT_LT(a_bed, 2e-3 * g);
  EXPECT_LT(a_corner, 2e-3 * g);
}

// The open relaxation boundary (paper §4.2): zones and the relaxation function (P20), kinds
// by position, the segment mass flux (P14-P19), the relaxation blend (P21) and the
// free-surface particles (Fig. 4), the MLS reconstruction for open particles (P22-P31),
// the analytic far fields, and the return current at the open ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "coupling/far_field.hpp"
#include "coupling/open_boundary.hpp"
#include "coupling/sph_open.hpp"
#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "waves/ramp.hpp"

using namespace hywave;
using namespace hywave::coupling;
using sph::Kind;

namespace {

constexpr double kDx = 0.02, kDepth = 0.5;

OpenEndGeometry left_end() {  // open zone [0.94, 1.0], relaxation [1.0, 2.0]
  OpenEndGeometry g;
  g.side = +1;
  g.x_outer = 0.94;
  g.x_open = 1.0;
  g.x_fluid = 2.0;
  return g;
}

OpenBoundarySettings settings() {
  OpenBoundarySettings s;
  s.dx = kDx;
  s.fluid.c0 = 22.0;
  s.z_top = 0.2;
  return s;
}

double flat_bed(double) { return -kDepth; }

// A lattice of water from x0 to x1 (all kind fluid), surface at z = 0.
sph::Particles lattice(double x0, double x1) {
  sph::Particles P;
  const int nx = static_cast<int>(std::lround((x1 - x0) / kDx));
  const int nz = static_cast<int>(std::lround(kDepth / kDx));
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k)
      P.add(x0 + (i + 0.5) * kDx, -kDepth + (k + 0.5) * kDx, 0.0, 0.0, 1000.0, 1000.0 * kDx * kDx,
            Kind::fluid);
  return P;
}

OpenEnd::Changes changes_for(const sph::Particles& P) {
  OpenEnd::Changes ch;
  ch.marked.assign(P.size(), 0);
  return ch;
}

// The relaxation zone's surface off its level near the open interface of lattice(0.94, ..):
// three adjacent columns (x = 1.03-1.07) lowered by three layers (an addition needs the
// surface low over a column and its two neighbours: the middle one qualifies, the outer two
// each have a neighbour at the normal level), the top particle at x = 1.15 raised by 2.5
// layers, and u = 0.05 everywhere.
void unlevel_surface(sph::Particles& P) {
  std::size_t high = P.size();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (std::abs(P.x[i] - 1.15) < 1e-9 && P.z[i] > -0.02) high = i;
  ASSERT_LT(high, P.size());
  std::vector<std::size_t> drop;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (double xc : {1.03, 1.05, 1.07})
      if (std::abs(P.x[i] - xc) < 1e-9 && P.z[i] > -0.055) drop.push_back(i);  // top 3 rows
  ASSERT_EQ(drop.size(), 9u);
  P.z[high] += 2.5 * kDx;
  for (std::size_t i = 0; i < P.size(); ++i) P.u[i] = 0.05;
  P.remove(drop);
}

}  // namespace

TEST(OpenBoundary, RelaxationFunctionIsOneAtTheFluidAndZeroAtTheOpenInterface) {
  for (int side : {+1, -1}) {
    OpenEndGeometry g = left_end();
    if (side < 0) g = {-1, 5.06, 5.0, 4.0, 3.5};  // the mirror image at a right end
    EXPECT_NEAR(g.alpha(g.x_open), 0.0, 1e-15);
    EXPECT_NEAR(g.alpha(g.x_fluid), 1.0, 1e-15);
    // (P20) at mid-zone: chi = 1/2
    const double mid = 0.5 * (g.x_open + g.x_fluid);
    EXPECT_NEAR(g.alpha(mid), 1.0 - (std::exp(std::pow(0.5, 3.5)) - 1.0) / (std::exp(1.0) - 1.0),
                1e-14);
    double prev = -1.0;  // monotone from the open side to the fluid side
    for (int k = 0; k <= 100; ++k) {
      const double x = g.x_open + (g.x_fluid - g.x_open) * k / 100.0;
      EXPECT_GE(g.alpha(x), prev - 1e-15);
      prev = g.alpha(x);
    }
    using W = OpenEndGeometry::Where;
    EXPECT_EQ(g.where(g.x_outer - side * 0.001), W::outside);
    EXPECT_EQ(g.where(g.x_outer + side * 0.001), W::open);
    EXPECT_EQ(g.where(g.x_open + side * 0.001), W::relaxation);
    EXPECT_EQ(g.where(g.x_fluid + side * 0.001), W::fluid);
  }
}

TEST(OpenBoundary, ParticlesChangeKindByPositionAndLeaveThroughTheOuterBoundary) {
  StillWater far;
  OpenBoundarySettings st = settings();
  st.inflow = OpenBoundarySettings::Inflow::segments;  // which keeps the removed mass (P16-P19)
  OpenEnd end(left_end(), st, flat_bed, far);
  sph::Particles P = lattice(0.94, 2.5);
  P.add(0.93, -0.24, -0.1, 0.0, 1000.0, 0.4, Kind::open);  // outside: removed
  auto ch = changes_for(P);
  OpenBoundaryLedger L;
  end.classify(P, ch, L);
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const Kind expect = P.x[i] < 1.0 ? Kind::open : P.x[i] < 2.0 ? Kind::relaxation : Kind::fluid;
    ASSERT_EQ(P.kind[i], expect) << P.x[i];
  }
  ASSERT_EQ(ch.remove.size(), 1u);
  EXPECT_EQ(ch.remove[0], P.size() - 1);
  EXPECT_EQ(L.removed_outside, 1);
  // its mass went to the two segments around z = -0.24 (centres -0.25, -0.23), half each
  const auto& m = end.segment_mass();
  double total = 0.0;
  for (double v : m) total += v;
  EXPECT_NEAR(total, 0.4, 1e-15);
  EXPECT_NEAR(m[12], 0.2, 1e-12);  // centre -0.5 + 12.5 dx = -0.25
  EXPECT_NEAR(m[13], 0.2, 1e-12);
}

TEST(OpenBoundary, SegmentFluxInjectsOneParticleMassPerInflowOfOneParticleMass) {
  // A uniform current U through the outer boundary for time T: each wet segment takes in
  // rho dx U T (P14); it injects a particle at its centre whenever its budget passes one
  // particle mass (P15), so injected + kept = inflow exactly.
  const double U = 0.1, dt = 1e-3;
  UniformCurrent far(U);
  OpenBoundarySettings st = settings();
  st.inflow = OpenBoundarySettings::Inflow::segments;
  OpenEnd end(left_end(), st, flat_bed, far);
  sph::Particles P;  // no particles needed for inflow
  OpenBoundaryLedger L;
  double injected_mass = 0.0;
  const int steps = 1010;
  for (int s = 0; s < steps; ++s) {
    auto ch = changes_for(P);
    end.mass_flux(P, s * dt, dt, ch, L);
    for (const auto& a : ch.add) {
      injected_mass += a.m;
      EXPECT_EQ(a.kind, Kind::open);
      EXPECT_DOUBLE_EQ(a.x, 0.94);
      EXPECT_NEAR(std::fmod(a.z + kDepth, kDx), 0.5 * kDx, 1e-12);  // a segment centre
      EXPECT_DOUBLE_EQ(a.u, U);
    }
  }
  double kept = 0.0;
  for (double v : end.segment_mass()) kept += v;
  double inflow = 0.0;  // rho_s is hydrostatic at each segment centre
  for (int k = 0; k < 25; ++k) {
    const double z = -kDepth + (k + 0.5) * kDx;
    inflow += 1000.0 * std::exp(9.81 * (0.0 - z) / (22.0 * 22.0)) * kDx * U * dt * steps;
  }
  EXPECT_NEAR(injected_mass + kept, inflow, 1e-9 * inflow);
  // 1.01 s at 0.1 m/s carries 5.05 particle masses: five particles per segment
  EXPECT_EQ(L.injected, 25 * 5);
}

TEST(OpenBoundary, SegmentBelowMinusOneParticleRemovesTheNearestOpenParticle) {
  UniformCurrent far(-0.1);  // outflow
  OpenBoundarySettings st = settings();
  st.inflow = OpenBoundarySettings::Inflow::segments;
  OpenEnd end(left_end(), st, flat_bed, far);
  sph::Particles P = lattice(0.94, 1.2);
  auto ch0 = changes_for(P);
  OpenBoundaryLedger L;
  end.classify(P, ch0, L);
  std::int64_t removed = 0;
  for (int s = 0; s < 250 && removed == 0; ++s) {  // 0.25 s: -1.25 particle masses
    auto ch = changes_for(P);
    end.mass_flux(P, s * 1e-3, 1e-3, ch, L);
    for (std::size_t i : ch.remove) {
      EXPECT_EQ(P.kind[i], Kind::open);
      EXPECT_NEAR(P.x[i], 0.95, 1e-12);  // the outermost column is the nearest
      ++removed;
    }
  }
  EXPECT_GT(removed, 0);
  EXPECT_EQ(L.removed_segment, removed);
}

namespace {

// u = U sin(2 pi t / T) everywhere, eta = 0: the open zone's particles swing back and forth
// through the outer boundary, as under a wave.
class OscillatingCurrent final : public FarField {
 public:
  OscillatingCurrent(double U, double T) : U_(U), T_(T) {}
  double eta(double, double) const override { return 0.0; }
  waves::Velocity velocity(double, double, double t) const override {
    return {U_ * std::sin(2.0 * M_PI * t / T_), 0.0};
  }

 private:
  double U_, T_;
};

// One step of an open end whose particles all move with its far field (the solver's part
// replaced by the same motion: open particles by advect_open, the others alike), then the
// boundary's kinds, inflow and removals.
void step_with_the_far_field(OpenEnd& end, const FarField& far, sph::Particles& P, double t,
                             double dt, OpenBoundaryLedger& L) {
  end.advect_open(P, t, dt);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] != Kind::open) {
      const auto v = far.velocity(P.x[i], P.z[i], t - 0.5 * dt);
      P.x[i] += dt * v.u;
      P.z[i] += dt * v.w;
    }
  auto ch = changes_for(P);
  end.classify(P, ch, L);
  end.mass_flux(P, t, dt, ch, L);
  P.remove(std::move(ch.remove));
  for (const auto& a : ch.add) P.add(a.x, a.z, a.u, a.w, a.rho, a.m, a.kind);
}

}  // namespace

TEST(OpenBoundary, AnOscillatingCurrentKeepsTheOpenZonesLatticeWhole) {
  // Every particle moves with the far field (the solver's part replaced by the same rigid
  // motion), so the lattice stays perfect unless the boundary's removals and injections
  // break it. The swing, +-2 dx over a period, takes particles out through the outer
  // boundary and brings them back in by injection, which must fall in step with the rows
  // they join. Both inflows keep this lattice (a wave's vertical motion is what breaks the
  // segments' budget: AWaveKeepsTheOpenZoneFull).
  const double U = 0.1, T = 2.5, dt = 1e-3;
  OscillatingCurrent far(U, T);
  for (auto inflow : {OpenBoundarySettings::Inflow::rows, OpenBoundarySettings::Inflow::segments}) {
    OpenBoundarySettings st = settings();
    st.inflow = inflow;
    OpenEnd end(left_end(), st, flat_bed, far);
    sph::Particles P = lattice(0.94, 2.5);
    OpenBoundaryLedger L;
    {
      auto ch = changes_for(P);
      end.classify(P, ch, L);
    }
    const int steps = static_cast<int>(std::lround(8 * T / dt));
    for (int s = 1; s <= steps; ++s) step_with_the_far_field(end, far, P, s * dt, dt, L);
    ASSERT_GT(L.injected, 100);
    // after eight periods the lattice is back where it started: each row's particles from
    // the outer boundary to x = 1.3 spaced dx apart
    double worst_gap = 0.0, closest = 1.0;
    for (int k = 0; k < 25; ++k) {
      const double zc = -kDepth + (k + 0.5) * kDx;
      std::vector<double> row;
      for (std::size_t i = 0; i < P.size(); ++i)
        if (std::abs(P.z[i] - zc) < 0.5 * kDx && P.x[i] < 1.3) row.push_back(P.x[i]);
      std::sort(row.begin(), row.end());
      ASSERT_GE(row.size(), 2u);
      EXPECT_LT(row.front() - 0.94, kDx) << "row " << k;  // no gap at the outer boundary
      for (std::size_t j = 1; j < row.size(); ++j) {
        worst_gap = std::max(worst_gap, row[j] - row[j - 1]);
        closest = std::min(closest, row[j] - row[j - 1]);
      }
    }
    EXPECT_LT(worst_gap, 1.05 * kDx);
    EXPECT_GT(closest, 0.95 * kDx);
  }
}

TEST(OpenBoundary, AWaveKeepsTheOpenZoneFull) {
  // A linear wave (H = 0.05 m, T = 2.5 s, 0.5 m of water) through the open end, every
  // particle moving with the far field (the solver's part replaced by the same motion): the
  // water in the first 0.3 m must stay the far field's, N = V / dx^2, while the rows swing
  // in and out through the outer boundary. Mean of N - V/dx^2 over periods 5-8: rows -2.2
  // particles; the segments' budget (P14-P15) -17.6, still falling, with 7824 injections
  // where the wave brings in 750 (its injections fell out of step with the rows and most
  // left again at once: mass_flux.cpp).
  const double dt = 1e-3, T = 2.5;
  waves::WaveParams wp;
  wp.type = waves::WaveType::linear;
  wp.height = 0.05;
  wp.period = T;
  TheoryFarField far(waves::make_wave_theory(wp, kDepth, 9.81), T);
  OpenBoundarySettings st = settings();
  st.inflow = OpenBoundarySettings::Inflow::rows;
  OpenEnd end(left_end(), st, flat_bed, far);
  sph::Particles P = lattice(0.94, 2.5);
  OpenBoundaryLedger L;
  {
    auto ch = changes_for(P);
    end.classify(P, ch, L);
  }
  const double x_end = 1.24;
  double excess = 0.0;
  int samples = 0;
  const int steps = static_cast<int>(std::lround(8 * T / dt));
  for (int s = 1; s <= steps; ++s) {
    const double t = s * dt;
    step_with_the_far_field(end, far, P, t, dt, L);
    if (t > 4 * T && s % 50 == 0) {
      int n = 0;
      for (std::size_t i = 0; i < P.size(); ++i) n += P.x[i] < x_end;
      double volume = 0.0;  // midpoint rule, 1 mm intervals
      const int m = static_cast<int>(std::lround((x_end - 0.94) / 0.001));
      for (int q = 0; q < m; ++q) volume += 0.001 * (kDepth + far.eta(0.94 + 0.001 * (q + 0.5), t));
      excess += n - volume / (kDx * kDx);
      ++samples;
    }
  }
  ASSERT_GT(samples, 150);
  // each row took in what the wave brings through, no more (the swing u/omega is +-0.047 m
  // at the surface, +-0.040 m at the bed: 4-4.7 particles a period, the first period
  // ramped): about 25 x 4.3 x 7 = 750
  EXPECT_GT(L.injected, 650);
  EXPECT_LT(L.injected, 850);
  EXPECT_LT(std::abs(excess / samples), 5.0);  // a fifth of a column
}

TEST(OpenBoundary, RelaxationBlendsUAndBringsTheSurfaceToTheBlendedLevel) {
  UniformCurrent far(0.2);
  OpenEnd end(left_end(), settings(), flat_bed, far);
  sph::Particles P = lattice(0.94, 2.5);
  auto ch = changes_for(P);
  OpenBoundaryLedger L;
  end.classify(P, ch, L);
  ASSERT_NO_FATAL_FAILURE(unlevel_surface(P));
  ch = changes_for(P);
  end.relax(P, 0.0, 0.0, ch, L);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::relaxation) continue;
    const double a = left_end().alpha(P.x[i]);
    // (P21), alpha_r from the end's table: within 2e-8 of (P20)
    ASSERT_NEAR(P.u[i], a * 0.05 + (1.0 - a) * 0.2, 2e-8 * 0.15);
  }
  // the raised particle is removed; the lowered column gets one particle dx above its top
  EXPECT_EQ(L.surface_removed, 1);
  EXPECT_EQ(L.surface_added, 1);
  ASSERT_EQ(ch.add.size(), 1u);
  EXPECT_NEAR(ch.add[0].x, 1.05, 1e-12);
  EXPECT_NEAR(ch.add[0].z, -0.05, 1e-12);  // top left at -0.07, plus dx
  EXPECT_EQ(ch.add[0].kind, Kind::relaxation);
  // the ledger carries their mass apart (sph_ledger.csv)
  EXPECT_DOUBLE_EQ(L.surface_mass_out, 1000.0 * kDx * kDx);  // the lattice's mass
  EXPECT_DOUBLE_EQ(L.surface_mass_in, ch.add[0].m);
}

// coupling.surface_particles: false: the zone blends the velocity and leaves the surface be.
TEST(OpenBoundary, RelaxationWithoutSurfaceParticlesLeavesTheSurfaceFree) {
  UniformCurrent far(0.2);
  OpenBoundarySettings s = settings();
  s.surface_particles = false;
  OpenEnd end(left_end(), s, flat_bed, far);
  sph::Particles P = lattice(0.94, 2.5);
  auto ch = changes_for(P);
  OpenBoundaryLedger L;
  end.classify(P, ch, L);
  ASSERT_NO_FATAL_FAILURE(unlevel_surface(P));
  ch = changes_for(P);
  end.relax(P, 0.0, 0.0, ch, L);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::relaxation) continue;
    ASSERT_NEAR(P.u[i], 0.05 + (1.0 - left_end().alpha(P.x[i])) * 0.15, 3e-9);
  }
  EXPECT_EQ(L.surface_removed + L.surface_added, 0);
  EXPECT_TRUE(ch.add.empty());
  EXPECT_TRUE(ch.remove.empty());
}

namespace {

// A left open end over the water lattice of 0.94-1.3 m (a uniform 0.3 m/s current as its
// far field) whose particles carry p_of and w_of: the open particles after set_open().
template <class P_of, class W_of>
sph::Particles open_particles_from(const OpenBoundarySettings& s, P_of p_of, W_of w_of,
                                   OpenBoundaryLedger& L) {
  UniformCurrent far(0.3);
  OpenEnd end(left_end(), s, flat_bed, far);
  sph::Particles P = lattice(0.94, 1.3);
  auto ch = changes_for(P);
  end.classify(P, ch, L);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.p[i] = p_of(P.x[i], P.z[i]);
    P.w[i] = w_of(P.x[i], P.z[i]);
  }
  const sph::Kernel K(sph::KernelType::wendland_c2, 1.33 * kDx);
  sph::CellList cells(K.support() + 0.1 * K.h());
  cells.build(P.x.data(), P.z.data(), P.size());
  end.set_open(P, cells, K, 0.0, L);
  return P;
}

}  // namespace

TEST(OpenBoundary, RelaxWBlendsTheVerticalVelocityAsU) {
  // coupling.relax_w: (P21) on w as on u_x, w <- alpha_r w + (1 - alpha_r) w^F; without it
  // the relaxation particles keep the SPH's w (the paper)
  waves::WaveParams wp;
  wp.type = waves::WaveType::linear;
  wp.height = 0.05;
  wp.period = 2.0;
  TheoryFarField far(waves::make_wave_theory(wp, kDepth, 9.81), 0.0);
  const double t = 0.3;
  for (bool relax_w : {false, true}) {
    OpenBoundarySettings st = settings();
    st.relax_w = relax_w;
    OpenEnd end(left_end(), st, flat_bed, far);
    sph::Particles P = lattice(0.94, 2.5);
    auto ch = changes_for(P);
    OpenBoundaryLedger L;
    end.classify(P, ch, L);
    for (std::size_t i = 0; i < P.size(); ++i) P.w[i] = 0.01;
    end.relax(P, t, 0.0, ch, L);
    int checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::relaxation || ch.marked[i]) continue;
      const double a = left_end().alpha(P.x[i]);
      const double w_far = far.velocity(P.x[i], P.z[i], t).w;
      ASSERT_NEAR(P.w[i], relax_w ? a * 0.01 + (1.0 - a) * w_far : 0.01, 1e-9) << P.x[i];
      checked += std::abs(w_far - 0.01) > 1e-3;  // places where the blend shows
    }
    EXPECT_GT(checked, 100);
  }
}

TEST(OpenBoundary, OpenParticlesGetLinearFieldsExactlyFromTheMls) {
  // Relaxation particles carry linear p and w: the quadratic MLS (P22-P30) reproduces them
  // at the interface nodes (x = 1.0), and (P31) with the Neumann condition carries p from
  // the nodes vertically with dp/dz: every open particle gets p(x_open, z_o), its own depth
  // at the interface; w is interpolated between the nodes (docs/theory.md); u comes from
  // the far field.
  auto p_of = [](double x, double z) { return 200.0 + 50.0 * x - 9810.0 * z; };
  auto w_of = [](double, double z) { return 0.02 + 0.1 * z; };
  OpenBoundaryLedger L;
  const sph::Particles P = open_particles_from(settings(), p_of, w_of, L);
  int checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::open) continue;
    // away from the surface (the top node's fit is one-sided but still exact for linear
    // data) and the bed (no ghosts here: the lower nodes are one-sided too)
    EXPECT_NEAR(P.p[i], p_of(1.0, P.z[i]), 1e-6) << P.x[i] << " " << P.z[i];
    EXPECT_NEAR(P.w[i], w_of(P.x[i], P.z[i]), 1e-9);
    EXPECT_DOUBLE_EQ(P.u[i], 0.3);
    EXPECT_NEAR(P.rho[i], 1000.0 + P.p[i] / (22.0 * 22.0), 1e-9);
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 25);
  EXPECT_EQ(L.mls_fallbacks, 0);
}

TEST(OpenBoundary, TheLinearAndShepardFitsReproduceWhatTheyCan) {
  // coupling.open_fit: the linear MLS (three terms) is exact for linear p and w as the
  // quadratic is; the Shepard average, carried hydrostatically, for a hydrostatic p and a
  // uniform w (its one-sided average sits about a support inside the zone, so an x
  // gradient would be off by that).
  for (int terms : {3, 1}) {
    OpenBoundarySettings s = settings();
    s.fit_terms = terms;
    auto p_of = [terms](double x, double z) { return 200.0 + (terms == 3 ? 50.0 * x : 0.0) - 9810.0 * z; };
    auto w_of = [terms](double, double z) { return 0.02 + (terms == 3 ? 0.1 * z : 0.0); };
    OpenBoundaryLedger L;
    const sph::Particles P = open_particles_from(s, p_of, w_of, L);
    int checked = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::open) continue;
      EXPECT_NEAR(P.p[i], p_of(1.0, P.z[i]), 1e-6) << terms << ": " << P.x[i] << " " << P.z[i];
      EXPECT_NEAR(P.w[i], w_of(P.x[i], P.z[i]), 1e-9) << terms;
      ++checked;
    }
    EXPECT_EQ(checked, 3 * 25);
    EXPECT_EQ(L.mls_fallbacks, 0);
  }
}

TEST(FarField, TheoryFarFieldIsTheRampedTheory) {
  waves::WaveParams wp;
  wp.type = waves::WaveType::linear;
  wp.height = 0.1;
  wp.period = 2.0;
  TheoryFarField far(waves::make_wave_theory(wp, 0.66, 9.81), 4.0);
  const auto th = waves::make_wave_theory(wp, 0.66, 9.81);
  for (double t : {0.0, 1.0, 3.0, 5.0}) {
    const double r = waves::ramp(t, 4.0);
    EXPECT_NEAR(far.eta(2.0, t), r * th->eta(2.0, t), 1e-15);
    EXPECT_NEAR(far.velocity(2.0, -0.3, t).u, r * th->velocity(2.0, -0.3, t).u, 1e-15);
    EXPECT_NEAR(far.velocity(2.0, -0.3, t).w, r * th->velocity(2.0, -0.3, t).w, 1e-15);
  }
  EXPECT_EQ(far.eta(2.0, 0.0), 0.0);
}

TEST(OpenBoundary, UniformCurrentFlowsThroughAnSphDomainWithTwoOpenEnds) {
  // End to end (case file -> flume with two open ends -> 3 s): a 0.1 m/s current, ramped
  // up over 0.5 s, enters at the left and leaves at the right. The particles' mass changes
  // only through the boundary (ledger exact) and returns to its start in the mean (the
  // surface slope that accelerates the water through the 2 m domain during the ramp
  // relaxes over L / sqrt(g d) = 1 s); mid-domain the water moves with the current.
  const io::Case c = io::read_case_text(R"(
name: t
water_depth: 0.5
tank: {x_min: 0.0, x_max: 3.0}
time: {end: 3.0}
sph: {x_min: 0.5, x_max: 2.5, dx: 0.05, kernel: gaussian}
coupling: {source: current, current: 0.1, ramp_time: 0.5,
           regions: [{x_min: 0.5, x_max: 1.0}, {x_min: 2.0, x_max: 2.5}]}
)", "inline");
  const OpenLayout layout = hywave::open_layout(c);
  ASSERT_TRUE(layout.ends.left_outer && layout.ends.right_outer);
  EXPECT_NEAR(*layout.ends.left_outer, 0.5 - 0.2, 1e-12);  // 3h = 0.1995: four layers
  sph::Flume flume(flume_config(c), layout.ends);
  auto ob = hywave::attach_open_boundaries(c, flume, layout, analytic_far_field(c, 0.5));
  const double m0 = flume.fluid_mass();
  double worst = 0.0, sum = 0.0;
  int n = 0;
  std::size_t layout_steps = 0;
  while (flume.time() < 3.0) {
    const auto layout0 = flume.particles().layout;
    coupling::open_boundary_step(*ob, flume, flume.step());
    // between steps the cell list indexes the particles as they are (gauges query it)
    layout_steps += flume.particles().layout != layout0;
    ASSERT_EQ(flume.solver().cells().order().size(), flume.particles().size());
    worst = std::max(worst, std::abs(flume.fluid_mass() - m0) / m0);
    if (flume.time() > 2.0) sum += flume.fluid_mass(), ++n;
  }
  const auto& L = ob->ledger();
  EXPECT_GT(L.injected, 0);
  EXPECT_GT(L.removed_outside, 0);
  EXPECT_GT(layout_steps, 0u);
  EXPECT_NEAR(flume.fluid_mass(), m0 + ob->net_inflow(), 1e-10 * m0);  // ledger exact
  // per end (open_boundary.csv): in at the left, out at the right, their sum the ledger's;
  // each about the current's 0.1 m/s x 0.5 m x 1000 kg/m^3 over the 2.75 s past the ramp
  const auto& per_end = ob->net_inflow_per_end();
  ASSERT_EQ(per_end.size(), 2u);
  EXPECT_NEAR(per_end[0] + per_end[1], ob->net_inflow(), 1e-10 * m0);
  EXPECT_NEAR(per_end[0], 137.5, 0.15 * 137.5);
  EXPECT_NEAR(per_end[1], -137.5, 0.15 * 137.5);
  // Columns enter and leave whole (one column: 1/44 = 2.3 % at dx = 0.05). A column leaves
  // when its centres cross the right end's outer boundary; at the left a column enters when
  // the outermost one is a dx in (coupling.open_inflow: rows), which is the same moment for
  // a lattice that started half a spacing from both boundaries: the mass stays m0.
  // (The segments' budget let in a column half a spacing late: 1.1 % less on average.)
  EXPECT_LT(worst, 0.03);
  EXPECT_NEAR(sum / n, m0, 0.004 * m0);
  EXPECT_EQ(L.surface_added + L.surface_removed, 0);  // a flat surface stays flat
  // mid-domain, mid-depth: the current, within the seiche left by the start-up (the 20 s
  // run of cases/verification/open_uniform_current.yaml measures the settled profile)
  double p, u, w;
  ASSERT_TRUE(flume.probe(1.5, -0.25, p, u, w));
  EXPECT_NEAR(u, 0.1, 0.02);
  EXPECT_NEAR(w, 0.0, 0.01);
}

namespace {

// A linear long wave of amplitude a travelling along `dir` (+1 or -1) on a mean current U0
// in depth d: eta = a sin(omega t - dir k x), u = U0 + dir (c/d) eta, uniform over the
// depth and above the surface. Its flux above the still level is eta u exactly, with mean
// c a^2 / (2 d) along dir; below it, d u, with mean d U0.
class LongWave final : public FarField {
 public:
  LongWave(double a, double T, double d, double U0, int dir) : a_(a), d_(d), U0_(U0), dir_(dir) {
    omega_ = 2 * M_PI / T;
    c_ = std::sqrt(9.81 * d);
    k_ = omega_ / c_;
  }
  double eta(double x, double t) const override { return a_ * std::sin(omega_ * t - dir_ * k_ * x); }
  waves::Velocity velocity(double x, double, double t) const override {
    return {U0_ + dir_ * c_ / d_ * eta(x, t), 0.0};
  }
  double transport() const { return c_ * a_ * a_ / (2 * d_); }  // along dir

 private:
  double a_, d_, U0_, omega_ = 0, c_ = 0, k_ = 0;
  int dir_;
};

// Advances `rc` from 0 to t_end in steps of dt, as the open boundaries do after each step.
void run_return_current(ReturnCurrent& rc, const FarField& far, double t_end, double dt) {
  for (double t = dt; t <= t_end + 1e-12; t += dt) rc.advance(far, t, dt);
}

}  // namespace

TEST(ReturnCurrent, EndInflowSplitsTheFluxAtTheStillLevel) {
  // A uniform u over the column: below = U d, above = U eta, in a crest and in a trough;
  // a right end counts -u.
  const double U = 0.3, d = 0.5;
  for (double eta : {0.04, -0.03}) {
    class Column final : public FarField {
     public:
      Column(double e, double u) : e_(e), u_(u) {}
      double eta(double, double) const override { return e_; }
      waves::Velocity velocity(double, double, double) const override { return {u_, 0.0}; }

     private:
      double e_, u_;
    } far(eta, U);
    const EndInflow left = end_inflow(far, +1, 0.0, -d, 0.0);
    EXPECT_NEAR(left.below, U * d, 1e-14);
    EXPECT_NEAR(left.above, U * eta, 1e-14);
    EXPECT_NEAR(left.total(), U * (eta + d), 1e-14);
    EXPECT_NEAR(end_inflow(far, -1, 0.0, -d, 0.0).total(), -U * (eta + d), 1e-14);
  }
}

TEST(ReturnCurrent, ReturnsTheMeanInflowSoTheSphSeesTheWavesReturnFlowAlone) {
  // Window = the period: the two box means remove the oscillations exactly (sinc^2 is zero
  // at 1/W and 2/W) and keep the mean inflow, the waves' transport c a^2 / (2 d) and the far
  // field's mean current U0 d. Returned over the depth d, the SPH's mean velocity at the
  // end is U0 - U_r = -c a^2 / (2 d^2): the waves' return flow, whatever U0.
  const double T = 2.0, a = 0.02, d = 0.5;
  for (double U0 : {0.0, 0.03}) {
    LongWave raw(a, T, d, U0, +1);
    ReturnCurrent rc(T);
    rc.add_end({+1, 0.0, -d});
    run_return_current(rc, raw, 1.0, 7e-4);
    const double mean = raw.transport() / d + U0;
    EXPECT_GT(std::abs(rc.velocity() - mean), 0.1 * mean);  // within the first window: not yet
    run_return_current(rc, raw, 3.0 * T, 7e-4);
    EXPECT_NEAR(rc.velocity(), mean, 1e-4 * raw.transport() / d);
    // the SPH sees the flow less the current
    auto raw_ptr = std::make_shared<LongWave>(a, T, d, U0, +1);
    ReturnCurrentFarField seen(raw_ptr, rc);
    EXPECT_NEAR(seen.velocity(0.3, -0.2, 1.234).u, raw.velocity(0.3, -0.2, 1.234).u - rc.velocity(), 1e-15);
    EXPECT_NEAR(U0 - rc.velocity(), -raw.transport() / d, 1e-4 * raw.transport() / d);
    EXPECT_EQ(seen.eta(0.3, 1.234), raw.eta(0.3, 1.234));
  }
}

TEST(ReturnCurrent, AtARightEndTheCurrentPointsInward) {
  // A right end (side -1) with a wave coming in along -x on a current toward -x: the
  // transport and the current's inflow are returned by a current toward +x.
  const double T = 1.0, a = 0.03, d = 0.4, U0 = -0.02;
  auto raw = std::make_shared<LongWave>(a, T, d, U0, -1);
  ReturnCurrent rc(T);
  rc.add_end({-1, 10.0, -d});
  run_return_current(rc, *raw, 3.0 * T, 1e-3);
  EXPECT_NEAR(rc.velocity(), raw->transport() / d - U0, 1e-4 * raw->transport() / d);
  ReturnCurrentFarField seen(raw, rc);
  EXPECT_NEAR(seen.velocity(9.9, -0.1, 0.0).u, raw->velocity(9.9, -0.1, 0.0).u + rc.velocity(), 1e-15);
}

TEST(ReturnCurrent, NoneWhereTheWavesLeaveThroughAnotherOpenEnd) {
  // A wave on a current through a domain open at both ends: the transport and the current
  // that enter at one end leave at the other, so the return current is zero; where the far
  // field's wave is weaker at the far end (damped on the way), the difference is returned.
  const double T = 2.0, a = 0.02, d = 0.5;
  LongWave raw(a, T, d, 0.1, +1);
  ReturnCurrent rc(T);
  rc.add_end({+1, 0.0, -d});
  rc.add_end({-1, 6.0, -d});
  run_return_current(rc, raw, 3.0 * T, 1e-3);
  EXPECT_NEAR(rc.velocity(), 0.0, 1e-6 * raw.transport() / d);
  EXPECT_EQ(rc.side_at(1.0), +1);
  EXPECT_EQ(rc.side_at(5.0), -1);
  // half the amplitude out at x = 6: (1 - 1/4) of the transport stays, over both depths
  class Damped final : public FarField {
   public:
    explicit Damped(const LongWave& w) : w_(w) {}
    double eta(double x, double t) const override { return (x > 3.0 ? 0.5 : 1.0) * w_.eta(x, t); }
    waves::Velocity velocity(double x, double z, double t) const override {
      waves::Velocity v = w_.velocity(x, z, t);
      v.u = 0.1 + (x > 3.0 ? 0.5 : 1.0) * (v.u - 0.1);
      return v;
    }

   private:
    const LongWave& w_;
  } damped(raw);
  ReturnCurrent rc2(T);
  rc2.add_end({+1, 0.0, -d});
  rc2.add_end({-1, 6.0, -d});
  run_return_current(rc2, damped, 3.0 * T, 1e-3);
  // the current's 0.1 d enters at one end and leaves at the other; at the far end the half
  // wave carries c (a/2)^2 / (2 d) out (the current's 0.1 eta above the still level has
  // zero mean)
  EXPECT_NEAR(rc2.velocity(), 0.75 * raw.transport() / (2 * d), 1e-4 * raw.transport() / d);
}

TEST(ReturnCurrent, ReturnsTheStokesWavesMassTransport) {
  // A second-order Stokes wave (no mean Eulerian current) carries g H^2 / (8 c) per unit
  // width; the return current over a period is that transport over the depth. The flux
  // of the full Stokes-2 field differs at fourth order in kA: 1.8 % at H = 0.1 m, T = 2 s
  // in 0.66 m (kA = 0.07), 0.16 % at H = 0.03 m (the ratio of the squares).
  waves::WaveParams wp;
  wp.type = waves::WaveType::stokes2;
  wp.height = 0.03;
  wp.period = 2.0;
  const double d = 0.66, g = 9.81;
  auto theory = waves::make_wave_theory(wp, d, g);
  const double c = theory->wavelength() / theory->period();
  TheoryFarField raw(waves::make_wave_theory(wp, d, g), 0.0);
  ReturnCurrent rc(wp.period);
  rc.add_end({+1, 0.0, -d});
  run_return_current(rc, raw, 3.0 * wp.period, 1e-3);
  const double transport = g * wp.height * wp.height / (8.0 * c);
  EXPECT_NEAR(rc.velocity() * d, transport, 0.005 * transport);  // 0.16 %: fourth order
}

// Fixed structures (sph/structure.hpp): a submerged body carries its buoyancy, a thin wall
// with water on both sides holds it at rest, and no water enters either.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"

using namespace hywave;

namespace {

struct Held {
  double fx = 0, fz = 0, my = 0, v_max = 0;
  int inside = 0;
};

// A 1 m x 0.5 m tank at dx = 0.02 with `body` in it, run from rest for t_end; the force
// averaged over the second half, the largest speed and the water found inside at the end.
Held hold(const std::vector<std::array<double, 2>>& body, double t_end, const char* scheme = "dual") {
  const io::Case c = io::read_case_text(std::string(R"(
name: body
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 2.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.02, scheme: )") + scheme + "}\n", "body.yaml");
  sph::FlumeConfig cfg = flume_config(c);
  cfg.structures.push_back({"body", body});
  sph::Flume flume(cfg);
  Held h;
  int n = 0;
  while (flume.time() < t_end) {
    flume.step();
    if (flume.time() < 0.5 * t_end) continue;
    const auto f = flume.structure_forces();
    h.fx += f[0].fx, h.fz += f[0].fz, h.my += f[0].my;
    ++n;
  }
  h.fx /= n, h.fz /= n, h.my /= n;
  const sph::Particles& P = flume.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!sph::is_water(P.kind[i])) continue;
    h.v_max = std::max(h.v_max, std::hypot(P.u[i], P.w[i]));
    h.inside += flume.structures()->inside(P.x[i], P.z[i]);
  }
  return h;
}

// g times the mass of the weakly compressible water the body displaces: the density of the
// hydrostatic column, rho0 exp(g (0 - z) / c0^2), over the body's area below z = 0
double buoyancy(double x0, double x1, double z0, double z1, double c0) {
  const double g = 9.81, rho0 = 1000.0;
  const double top = std::min(z1, 0.0);
  // int rho dz from z0 to top
  const double k = g / (c0 * c0);
  const double mass = rho0 * (x1 - x0) * (std::exp(-k * z0) - std::exp(-k * top)) / k;
  return g * mass;
}

}  // namespace

TEST(SphStructure, SubmergedRectangleCarriesItsBuoyancy) {
  const double c0 = 10.0 * std::sqrt(9.81 * 0.5);
  const Held h = hold({{0.4, -0.34}, {0.6, -0.34}, {0.6, -0.24}, {0.4, -0.24}}, 1.5);
  const double B = buoyancy(0.4, 0.6, -0.34, -0.24, c0);  // 197.4 N/m (rho0 g A = 196.2)
  EXPECT_NEAR(h.fz, B, 0.01 * B);
  EXPECT_LT(std::abs(h.fx), 0.01 * B);
  EXPECT_LT(std::abs(h.my), 0.01 * B * 0.1);  // symmetric: no moment about the centroid
  EXPECT_EQ(h.inside, 0);
  EXPECT_LT(h.v_max, 0.02 * std::sqrt(9.81 * 0.5));
}

// A wall three particles thick through the surface, 0.3 m into the 0.5 m of water: each
// side sees only its own ghosts. Held at rest, the water pushes it equally from both
// sides (rho g a^2 / 2 = 441 N/m each) and up by the buoyancy of its submerged part.
TEST(SphStructure, ThinWallThroughTheSurfaceIsHeldFromBothSides) {
  const double c0 = 10.0 * std::sqrt(9.81 * 0.5);
  for (const char* scheme : {"dual", "paper"}) {
    const Held h = hold({{0.48, -0.3}, {0.54, -0.3}, {0.54, 0.1}, {0.48, 0.1}}, 1.0, scheme);
    const double side = 0.5 * 1000.0 * 9.81 * 0.3 * 0.3, B = buoyancy(0.48, 0.54, -0.3, 0.1, c0);
    EXPECT_LT(std::abs(h.fx), 0.02 * side) << scheme;
    EXPECT_NEAR(h.fz, B, 0.05 * B) << scheme;
    EXPECT_EQ(h.inside, 0) << scheme;
    EXPECT_LT(h.v_max, 0.02 * std::sqrt(9.81 * 0.5)) << scheme;
  }
}

// A wall 3 dx thick standing on the bed, its top 0.2 m under the surface (an OWC's front
// wall): the bed's ghosts beneath it mirror through its feet's corners into the water beside
// it (Structures::mirror_out), so the corners hold still water. The water presses on its
// top only: fz = -p(-0.2 m) times its width, p of the weakly compressible column.
TEST(SphStructure, WallStandingOnTheBedHoldsStillWater) {
  const double c0 = 10.0 * std::sqrt(9.81 * 0.5);
  const Held h = hold({{0.48, -0.5}, {0.54, -0.5}, {0.54, -0.2}, {0.48, -0.2}}, 1.5);
  const double p_top = c0 * c0 * 1000.0 * (std::exp(9.81 * 0.2 / (c0 * c0)) - 1.0);
  const double F = p_top * 0.06;  // 117.8 N/m
  EXPECT_NEAR(h.fz, -F, 0.03 * F);
  EXPECT_LT(std::abs(h.fx), 0.01 * 0.5 * 1000.0 * 9.81 * 0.25);  // of one side's push
  EXPECT_EQ(h.inside, 0);
  EXPECT_LT(h.v_max, 0.02 * std::sqrt(9.81 * 0.5));
}

namespace {

// A lip wall 3 dx thick hangs into still water; the chamber behind it is pressurised to
// 200 Pa, ramped in, which drives water out under the tip; then the pressure stays. The
// kinetic energy of the water within `window` of the lip's centre at t_ref and at t_end.
std::array<double, 2> lip_energy(const std::string& tank, double lip_x, double window, double t_ref,
                                 double t_end) {
  const io::Case c = io::read_case_text(tank, "lip.yaml");
  sph::Flume flume(flume_config(c));
  auto energy = [&] {
    const sph::Particles& P = flume.particles();
    double e = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (sph::is_water(P.kind[i]) && std::abs(P.x[i] - lip_x) < window)
        e += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.w[i] * P.w[i]);
    return e;
  };
  while (flume.time() < t_ref - 1e-9) flume.step(t_ref);
  const double e_ref = energy();
  while (flume.time() < t_end - 1e-9) flume.step(t_end);
  EXPECT_EQ(flume.wall_reflections(), 0u);
  return {e_ref, energy()};
}

}  // namespace

// Flow around a lip's tip comes to rest as viscosity takes it. dx = 0.02, 0.5 m of water,
// a lip 0.06 m thick with 0.24 m draft, the ramp over 2 s: the energy at 8 s is below a
// tenth of its value at 2 s (measured 0.070; with the node's plain normal velocity
// mirrored the ghosts feed a vortex along the lip's faces: docs/validation/sph_chamber.md).
TEST(SphStructure, FlowAroundALipsTipComesToRest) {
  const auto e = lip_energy(R"(
name: lip
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 8.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.02}
structures:
  - {name: lip, polygon: [[0.46, -0.24], [0.52, -0.24], [0.52, 0.2], [0.46, 0.2]]}
chambers:
  - {name: owc, x_min: 0.52, x_max: 1.0, ceiling: 0.2, pto: {type: constant, pressure: 200, ramp_time: 2.0}}
)",
                            0.49, 0.33, 2.0, 8.0);
  EXPECT_GT(e[0], 0.0);
  EXPECT_LT(e[1], 0.1 * e[0]) << "kinetic energy near the lip " << e[0] << " J/m at 2 s, " << e[1] << " J/m at 8 s";
}

// The same at dx = 0.01 (0.3 m of water, a lip 0.03 m thick with 0.15 m draft, the ramp
// over 1.5 s): the energy at 6 s is below half its value at 2 s (measured 0.21; with the
// component along the node's direction mirrored at the tip's convex vertices, as an edge
// mirrors its normal one, it is 1.01 and rising: a jet from the tip's bottom face and a
// vortex pair below it).
TEST(SphStructure, FlowAroundALipsTipComesToRestAtFineResolution) {
  const auto e = lip_energy(R"(
name: lip
water_depth: 0.3
tank: {x_min: 0.0, x_max: 0.8}
time: {end: 6.0}
sph: {x_min: 0.0, x_max: 0.8, dx: 0.01}
structures:
  - {name: lip, polygon: [[0.4, -0.15], [0.43, -0.15], [0.43, 0.15], [0.4, 0.15]]}
chambers:
  - {name: owc, x_min: 0.43, x_max: 0.8, ceiling: 0.15, pto: {type: constant, pressure: 200, ramp_time: 1.5}}
)",
                            0.415, 0.25, 2.0, 6.0);
  EXPECT_GT(e[0], 0.0);
  EXPECT_LT(e[1], 0.5 * e[0]) << "kinetic energy near the lip " << e[0] << " J/m at 2 s, " << e[1] << " J/m at 6 s";
}

// The lip of a chamber held at 200 Pa carries the air's push on its dry inner face, from
// the chamber's level to its ceiling, as well as the water's: at rest the water's loads on
// the two faces cancel below the chamber's level and the outside water pushes on the band
// between the levels, so
//   fx = rho g (eta_out - eta_in)^2 / 2 - P (ceiling - eta_in),
// within 15 % at dx = 0.02 (measured -8.8 %; -5 % at dx = 0.01 with a 0.25 m draft: first
// order in dx, the water's pressure rising to P across a layer one support thick, here
// 0.08 m of the 0.21 m that the air loads).
TEST(SphStructure, ChambersAirPushesOnTheLipsDryFace) {
  const io::Case c = io::read_case_text(R"(
name: lip
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 5.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.02}
structures:
  - {name: lip, polygon: [[0.46, -0.24], [0.52, -0.24], [0.52, 0.2], [0.46, 0.2]]}
chambers:
  - {name: owc, x_min: 0.52, x_max: 1.0, ceiling: 0.2, pto: {type: constant, pressure: 200, ramp_time: 1.0}}
)",
                                        "lip.yaml");
  sph::Flume flume(flume_config(c));
  double fx = 0.0, expected = 0.0;
  int n = 0;
  while (flume.time() < 5.0 - 1e-9) {
    flume.step(5.0);
    if (flume.time() < 3.0) continue;
    const double eta_in = flume.chambers()->states()[0].level, eta_out = flume.eta_at(0.2);
    fx += flume.structure_forces()[0].fx;
    expected += 0.5 * 1000.0 * 9.81 * (eta_out - eta_in) * (eta_out - eta_in) - 200.0 * (0.2 - eta_in);
    ++n;
  }
  fx /= n, expected /= n;
  EXPECT_NEAR(fx, expected, 0.15 * std::abs(expected)) << "fx " << fx << " N/m, expected " << expected;
}

// Fixed structures (sph/structure.hpp): a submerged body carries its buoyancy, a thin wall
// with water on both sides holds it at rest, and no water enters either.
#include <gtest/gtest.h>

#include <cmath>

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

// Flow around a lip's tip comes to rest. A lip wall 3 dx thick hangs 0.25 m into 0.5 m of
// water; the chamber behind it is pressurised to 200 Pa over 2 s, which drives water out
// under the tip; then the pressure stays. The water's kinetic energy within 0.3 m of the
// lip must fall after the ramp, as viscosity takes it: at t = 8 s below half of its value
// at 2 s. (Ghosts that mirror the node's normal velocity unscaled feed a vortex along the
// lip's faces instead: its energy rises nearly threefold over the same time.)
TEST(SphStructure, FlowAroundALipsTipComesToRest) {
  const io::Case c = io::read_case_text(R"(
name: lip
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.0}
time: {end: 8.0}
sph: {x_min: 0.0, x_max: 1.0, dx: 0.02}
structures:
  - {name: lip, polygon: [[0.46, -0.25], [0.52, -0.25], [0.52, 0.2], [0.46, 0.2]]}
chambers:
  - {name: owc, x_min: 0.52, x_max: 1.0, ceiling: 0.2, pto: {type: constant, pressure: 200, ramp_time: 2.0}}
)",
                                        "lip.yaml");
  sph::Flume flume(flume_config(c));
  auto energy = [&] {
    const sph::Particles& P = flume.particles();
    double e = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (sph::is_water(P.kind[i]) && std::abs(P.x[i] - 0.49) < 0.33)
        e += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.w[i] * P.w[i]);
    return e;
  };
  while (flume.time() < 2.0 - 1e-9) flume.step(2.0);
  const double e2 = energy();
  while (flume.time() < 8.0 - 1e-9) flume.step(8.0);
  const double e8 = energy();
  EXPECT_GT(e2, 0.0);
  EXPECT_LT(e8, 0.5 * e2) << "kinetic energy near the lip " << e2 << " J/m at 2 s, " << e8 << " J/m at 8 s";
  EXPECT_EQ(flume.wall_reflections(), 0u);
}

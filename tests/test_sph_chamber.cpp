// Pneumatic chambers (sph/chamber.hpp): the air's pressure reaches the water. A chamber
// over the whole of a closed tank at a constant 200 Pa raises the pressure everywhere in
// the water by 200 Pa (the water cannot move: the level stays); the open chamber changes
// nothing.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/flume.hpp"

using namespace hywave;

namespace {

// the pressure at (0.3, z) for z = -0.27 and -0.06, averaged over t in [1, 2] s, with the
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
      if (flume.probe(0.3, k == 0 ? -0.27 : -0.06, p, u, w)) s[k] += p;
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

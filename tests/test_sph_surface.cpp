// Reading the SPH free surface (sph/gauge.hpp): the column-volume surface is exact on the
// still lattice (walls included), integrates to the water's volume for any particle
// arrangement, and passes a sinusoidal surface with the Gaussian's transfer function
// exp(-k^2 h^2 / 4). In a small closed tank its mean keeps the still level.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "app/assemble.hpp"
#include "io/case.hpp"
#include "sph/cell_list.hpp"
#include "sph/flume.hpp"
#include "sph/gauge.hpp"
#include "sph/solver.hpp"

using namespace hywave;
using namespace hywave::sph;

namespace {

constexpr double kDx = 0.02, kDepth = 0.3, kLength = 1.2, kH = 1.33 * kDx;

CellList cells_of(const Particles& P) {
  CellList cells(2.0 * kH);
  cells.build(P.x.data(), P.z.data(), P.size());
  return cells;
}

double read(const Particles& P, const CellList& cells, double x) {
  return column_surface(P, cells, x, kH, -kDepth, 0.0, kLength);
}

}  // namespace

// The hydrostatic block on the lattice (V_j = dx^2 exactly): still water reads 0 everywhere,
// at the walls too (the mirror images fold the Gaussian back). The bound is the sampled
// Gaussian's partition-of-unity error at h = 1.33 dx, 1.3e-6 of the depth.
TEST(SurfaceReading, ColumnVolumeIsExactOnTheStillLattice) {
  Particles P;
  add_fluid_block(P, 0.0, kLength, -kDepth, 0.0, kDx, 1000.0, 20.0, 9.81);
  const CellList cells = cells_of(P);
  for (double x : {0.0, 0.004, 0.013, 0.05, 0.3, 0.607, 0.61, 1.17, 1.2})
    EXPECT_NEAR(read(P, cells, x), 0.0, 2e-6 * kDepth) << "x = " << x;
}

// Any arrangement: positions shaken by up to 0.4 dx and densities by 0.5 %, so that the
// volumes m/rho differ from particle to particle. The reading's integral over the tank is
// the water's volume sum_j V_j (each Gaussian, with its images, integrates to 1 over it).
TEST(SurfaceReading, ColumnVolumeIntegratesToTheWatersVolume) {
  Particles P;
  add_fluid_block(P, 0.0, kLength, -kDepth, 0.0, kDx, 1000.0, 20.0, 9.81);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double volume = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] = std::clamp(P.x[i] + 0.4 * kDx * U(gen), 1e-9, kLength - 1e-9);
    P.z[i] += 0.4 * kDx * U(gen);
    P.rho[i] *= 1.0 + 5e-3 * U(gen);
    volume += P.m[i] / P.rho[i];
  }
  const CellList cells = cells_of(P);
  const int n = 4000;  // trapezoid at h/150: its error is far below the bound
  const double step = kLength / n;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double wgt = (k == 0 || k == n) ? 0.5 : 1.0;
    integral += wgt * step * (read(P, cells, k * step) + kDepth);
  }
  EXPECT_NEAR(integral, volume, 1e-6 * volume);
  // and the volume moved: the reading is not the still level everywhere
  double dev = 0.0;
  for (int k = 0; k <= 60; ++k) dev = std::max(dev, std::abs(read(P, cells, k * kLength / 60)));
  EXPECT_GT(dev, 1e-5);
}

// Columns on the lattice whose top particle carries the fraction of a layer that makes
// the column's volume d + a cos(k x_i) exactly: the reading is that surface filtered by
// the Gaussian, a exp(-k^2 h^2 / 4) cos(k x), here with k h = 0.28 (a 0.6 m wave at
// dx = 0.02; the filter takes 2 % off). The residual bound is the lattice's partition error
// on the depth plus the truncation of G at 3.5 h: 2e-6 of the depth.
TEST(SurfaceReading, ColumnVolumePassesAWaveWithTheGaussiansTransferFunction) {
  const double a = 0.03, k = 2.0 * M_PI / 0.6;
  Particles P;
  for (int i = 0; i * kDx < kLength - 1e-12; ++i) {
    const double x = (i + 0.5) * kDx, column = kDepth + a * std::cos(k * x);
    const int full = static_cast<int>(column / kDx);
    for (int l = 0; l <= full; ++l) {
      const double frac = l < full ? 1.0 : column / kDx - full;
      P.add(x, -kDepth + (l + 0.5) * kDx, 0.0, 0.0, 1000.0, 1000.0 * kDx * kDx * frac,
            Kind::fluid);
    }
  }
  const CellList cells = cells_of(P);
  const double gain = std::exp(-0.25 * k * k * kH * kH);
  EXPECT_LT(gain, 0.985);
  for (double x : {0.0, 0.1, 0.15, 0.3, 0.44, 0.6, 0.9, 1.2})
    EXPECT_NEAR(read(P, cells, x), gain * a * std::cos(k * x), 2e-6 * kDepth) << "x = " << x;
}

// A small closed tank at rest (the hydrostatic test's), 0.6 s: the start-up excites a
// seiche of about 1 mm, which both readings see alike mid-tank (measured: within 0.06 mm),
// but the tank mean of the column reading is the water's volume and stays at the still
// level within 5e-5 m (measured 2e-5: the density's acoustic transient), while the mean
// of the fraction reading moved 0.7 mm from t = 0 as the lattice near the surface
// settled (and reads 2.6 mm low next to the walls, where the ghosts are not water).
TEST(SurfaceReading, ColumnVolumeKeepsTheStillLevelOfAClosedTank) {
  const char* text = R"(
name: small_still
water_depth: 0.2
tank: {x_min: 0.0, x_max: 0.4}
time: {end: 1.0}
sph: {x_min: 0.0, x_max: 0.4, dx: 0.02, surface_reading: volume}
)";
  const io::Case c = io::read_case_text(text, "small_still.yaml");
  io::Case cf = c;
  cf.sph.surface_reading = io::SurfaceReading::fraction;
  Flume volume(hywave::flume_config(c)), fraction(hywave::flume_config(cf));
  auto tank_mean = [](const Flume& f) {
    double s = 0.0;
    for (int k = 0; k <= 40; ++k) s += ((k == 0 || k == 40) ? 0.5 : 1.0) * f.eta_at(0.01 * k) / 40;
    return s;
  };
  const double mean_f0 = tank_mean(fraction);
  for (double x : {0.0, 0.1, 0.23, 0.4}) EXPECT_NEAR(volume.eta_at(x), 0.0, 1e-6) << x;
  double worst_mean = 0.0, worst_pair = 0.0;
  for (double t_next = 0.1; t_next < 0.65; t_next += 0.1) {
    while (volume.time() < t_next) volume.step();
    while (fraction.time() < t_next) fraction.step();
    worst_mean = std::max(worst_mean, std::abs(tank_mean(volume)));
    worst_pair = std::max(worst_pair, std::abs(volume.eta_at(0.2) - fraction.eta_at(0.2)));
  }
  std::printf("closed tank, 0.6 s: tank-mean |eta| column %.1e m; fraction mean moved %.1e m\n",
              worst_mean, tank_mean(fraction) - mean_f0);
  EXPECT_LT(worst_mean, 5e-5);
  EXPECT_LT(worst_pair, 1.5e-4);
}

#include "app/coupling_advice.hpp"

#include <fmt/format.h>

#include <cmath>

#include "waves/wave_theory.hpp"

namespace hywave {

namespace {

// What the study measured at the edges of each setting's range (docs/coupling_guide.md,
// "The measured maps"; tools/coupling_study.py at dx = 0.02 m unless the setting is H/dx):
// the first harmonic past L_b against the FNPF-only wave, the reflection K_r before the
// region, and the noise at L_a against the interior.
struct Measured {
  double value;        // the setting at the study's point
  double error;        // a_1 past L_b [%]
  double kr;           // [%]
  double noise_la;     // [x the interior]
};

struct Range {
  const char* setting;      // as the message names it
  Measured lo, hi;          // the study's extreme points
  bool below, above;        // warn below lo, above hi
  const char* recommended;  // the guide's recommendation
};

// clang-format off
constexpr Range kLength{"the region's length", {0.25, -0.85, 0.67, 5.1}, {1.5, -0.51, 0.37, 4.9}, true, true,
                        "0.5-1.5 L (over 0.25-1.5 L the error past L_b moved by 0.34 points and the "
                        "reflection stayed at the FNPF-only flume's floor of about 1 %)"};
constexpr Range kBeta{"coupling.beta", {2.0, -0.14, 0.65, 4.6}, {5.0, -1.17, 0.41, 5.1}, true, true,
                      "2-3.5 (the error past L_b grows with beta: -0.14 / -0.67 / -1.17 % at 2 / 3.5 / 5)"};
constexpr Range kKh{"kh at the region", {0.61, 1.88, 0.49, 28.7}, {1.72, -2.56, 1.24, 5.9}, true, true,
                    "kh 0.6-1.7 (at kh 2.55, H/L 0.061, the wave past L_b was 11.3 % low and the "
                    "region reflected 5.2 %)"};
constexpr Range kSteepness{"H/L", {0.015, -1.11, 0.06, 12.3}, {0.046, -1.81, 1.48, 9.4}, false, true,
                           "H/L up to 0.046"};
constexpr Range kHeightOverDx{"H/dx", {1.5, -2.01, 0.43, 2.7}, {4.8, -1.07, 0.86, 26.9}, true, false,
                              "H/dx of 3 or more (-2.01 / -0.67 / -1.07 % at H/dx 1.5 / 3 / 4.8)"};
// clang-format on

std::string measured_at(const Measured& m, const char* unit) {
  return fmt::format("at {:g}{} the study measured the wave past L_b {:+.2f} % off the FNPF-only "
                     "wave, a reflection of {:.2f} % and noise at L_a {:.1f} x the interior",
                     m.value, unit, m.error, m.kr, m.noise_la);
}

// A warning when v lies outside [r.lo.value, r.hi.value] (a relative margin of 1e-6)
void against(std::vector<Advice>& out, const std::string& key, const Range& r, double v, const char* unit) {
  const double tol = 1e-6 * std::max(std::abs(r.lo.value), std::abs(r.hi.value));
  if ((!r.below || v >= r.lo.value - tol) && (!r.above || v <= r.hi.value + tol)) return;
  const Measured& edge = v < r.lo.value ? r.lo : r.hi;
  out.push_back({key, fmt::format("{} is {:.3g}{}, outside the range the coupling study measured "
                                  "({:g}-{:g}{}): {}; docs/coupling_guide.md recommends {}",
                                  r.setting, v, unit, r.lo.value, r.hi.value, unit,
                                  measured_at(edge, unit), r.recommended)});
}

}  // namespace

std::vector<Advice> coupling_advice(const io::Case& c) {
  std::vector<Advice> out;
  if (!c.sph.present || !c.coupling.present || !c.waves || c.waves->type == waves::WaveType::jonswap)
    return out;
  const double H = c.waves->height, T = c.waves->period;
  if (!(H > 0.0) || !(T > 0.0)) return out;
  against(out, "coupling.beta", kBeta, c.coupling.beta, "");
  against(out, "sph.dx", kHeightOverDx, H / c.sph.dx, "");
  for (std::size_t i = 0; i < c.coupling.regions.size(); ++i) {
    const auto& r = c.coupling.regions[i];
    const double depth = -c.bed(0.5 * (r[0] + r[1]));
    if (!(depth > 0.0)) continue;
    const double k = waves::wavenumber(2.0 * M_PI / T, depth, c.gravity), L = 2.0 * M_PI / k;
    const std::string key = fmt::format("coupling.regions[{}]", i);
    against(out, key, kLength, (r[1] - r[0]) / L, " L");
    against(out, key, kKh, k * depth, "");
    against(out, key, kSteepness, H / L, "");
  }
  return out;
}

}  // namespace hywave

// Geometry that is accepted and wrong is refused, by `check` and `run` alike (both read the
// case through io::read_case): concave, self-touching and repeated-point polygons,
// structures that overlap or crowd, chambers without walls or across one, and gauges or
// probes inside a solid (docs/validation/hostile_input.md).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/case.hpp"

namespace {

// the chamber flume of cases/verification/sph_chamber_constant.yaml: a lip at x 0.98-1.01
// and the chamber behind it to the right wall
std::string flume(const std::string& structures, const std::string& chambers, const std::string& extra = "") {
  return "name: hostile\nwater_depth: 0.5\ntank: {x_min: 0.0, x_max: 1.5}\ntime: {end: 1.0}\n"
         "sph: {x_min: 0.0, x_max: 1.5, dx: 0.01, kernel: gaussian}\n"
         "structures:\n" + structures + (chambers.empty() ? "" : "chambers:\n" + chambers) +
         "gauges: [{name: outside, x: 0.5}]\n" + extra;
}
const std::string kLip = "  - {name: lip, polygon: [[0.98, -0.25], [1.01, -0.25], [1.01, 0.2], [0.98, 0.2]]}\n";
const std::string kChamber =
    "  - {name: owc, x_min: 1.01, x_max: 1.5, ceiling: 0.2, pto: {type: constant, pressure: 200}}\n";

// the messages of the case's refusal ("" when it is accepted)
std::string refusal(const std::string& text) {
  try {
    hywave::io::read_case_text(text, "hostile.yaml");
  } catch (const hywave::InputError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& text, const std::string& why) {
  const std::string r = refusal(text);
  EXPECT_NE(r.find(why), std::string::npos) << "expected: " << why << "\ngot: " << (r.empty() ? "accepted" : r);
}

}  // namespace

TEST(HostileGeometry, TheChamberFlumeItselfIsAccepted) { EXPECT_EQ(refusal(flume(kLip, kChamber)), ""); }

TEST(HostileGeometry, ConcavePolygonsAnLAndAUAreRefused) {
  const std::string L = "  - {name: ell, polygon: [[0.3, -0.3], [0.6, -0.3], [0.6, -0.2], [0.4, -0.2], [0.4, -0.1], [0.3, -0.1]]}\n";
  expect_refused(flume(L + kLip, kChamber), "structure 'ell' is concave at point 3 (0.4, -0.2)");
  const std::string U = "  - {name: u, polygon: [[0.3, -0.3], [0.6, -0.3], [0.6, -0.1], [0.5, -0.1], [0.5, -0.2], "
                        "[0.4, -0.2], [0.4, -0.1], [0.3, -0.1]]}\n";
  expect_refused(flume(U + kLip, kChamber), "structure 'u' is concave at point 4");
}

TEST(HostileGeometry, RepeatedPointsBowTiesAndFarAwayStructuresAreNamedAsSuch) {
  const std::string rep = "  - {name: r, polygon: [[0.3, -0.3], [0.4, -0.3], [0.4, -0.3], [0.4, -0.2], [0.3, -0.2]]}\n";
  expect_refused(flume(rep + kLip, kChamber), "points 1 and 2 are the same point (0.4, -0.3)");
  const std::string bow = "  - {name: b, polygon: [[0.3, -0.3], [0.4, -0.2], [0.4, -0.3], [0.3, -0.2]]}\n";
  const std::string r = refusal(flume(bow + kLip, kChamber));
  EXPECT_NE(r.find("crosses or touches itself"), std::string::npos) << r;
  EXPECT_EQ(r.find("clockwise"), std::string::npos) << r;
  const std::string far = "  - {name: f, polygon: [[30, -0.3], [31, -0.3], [31, -0.2], [30, -0.2]]}\n";
  expect_refused(flume(far + kLip, kChamber), "structure 'f' spans x = [30, 31], outside the SPH domain");
}

TEST(HostileGeometry, OverlappingNestedOrCrowdedStructuresAreRefused) {
  const std::string over = "  - {name: o, polygon: [[0.95, -0.3], [1.0, -0.3], [1.0, -0.2], [0.95, -0.2]]}\n";
  expect_refused(flume(kLip + over, kChamber), "structure 'o' overlaps, touches or holds structure 'lip'");
  const std::string big = "  - {name: big, polygon: [[0.3, -0.4], [0.7, -0.4], [0.7, -0.1], [0.3, -0.1]]}\n";
  const std::string in = "  - {name: in, polygon: [[0.4, -0.3], [0.5, -0.3], [0.5, -0.2], [0.4, -0.2]]}\n";
  expect_refused(flume(big + in + kLip, kChamber), "structure 'in' overlaps, touches or holds structure 'big'");
  const std::string near = "  - {name: n, polygon: [[0.93, -0.3], [0.96, -0.3], [0.96, -0.2], [0.93, -0.2]]}\n";
  expect_refused(flume(kLip + near, kChamber), "structure 'n' stands 0.02 m from structure 'lip'");
}

TEST(HostileGeometry, ChambersNeedTheirWallsTheirWidthAndTheirOwnAir) {
  expect_refused(flume(kLip, kChamber + "  - {name: two, x_min: 1.2, x_max: 1.5, ceiling: 0.2, pto: {type: open}}\n"),
                 "chamber 'two' [1.2, 1.5] overlaps chamber 'owc'");
  expect_refused(flume(kLip, "  - {name: across, x_min: 0.5, x_max: 1.5, ceiling: 0.2, pto: {type: open}}\n"),
                 "structure 'lip' cuts the still water inside chamber 'across'");
  expect_refused(flume(kLip, "  - {name: bare, x_min: 0.3, x_max: 0.7, ceiling: 0.2, pto: {type: open}}\n"),
                 "chamber 'bare' has no wall at its left end x = 0.3");
  expect_refused(flume(kLip, "  - {name: thin, x_min: 1.01, x_max: 1.0101, ceiling: 0.2, pto: {type: open}}\n"),
                 "less than 4 particle spacings");
  expect_refused(flume(kLip, "  - {name: k, x_min: 1.01, x_max: 1.5, ceiling: 0.2, pto: {type: constant, "
                             "pressure: 100, coefficient: 3}}\n"),
                 "'coefficient' belongs to a linear pto, and this one is constant");
}

TEST(HostileGeometry, AChamberInARelaxationRegionIsRefused) {
  // the short coupled flume (coupling region [3, 4.5]) with a lip at 4.625 and the chamber
  // in front of it reaching back into the region
  std::ifstream f(std::string(HYWAVE_SOURCE_DIR) + "/cases/verification/coupled_wave_short.yaml");
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  const std::string lip = "structures:\n  - {name: lip, polygon: [[4.625, -0.2], [4.675, -0.2], [4.675, 0.2], [4.625, 0.2]]}\n";
  ASSERT_EQ(refusal(text + lip), "");
  const std::string r = refusal(text + lip + "chambers:\n  - {name: owc, x_min: 4.0, x_max: 4.625, ceiling: 0.2, "
                                               "pto: {type: open}}\n");
  EXPECT_NE(r.find("chamber 'owc' [4, 4.625] reaches within a kernel support"), std::string::npos) << r;
}

TEST(HostileGeometry, GaugesAndProbesInsideASolidAreRefused) {
  expect_refused(flume(kLip, kChamber, "probes: [{name: p, x: 0.995, z: -0.1}]\n"),
                 "probe 'p' at (x, z) = (0.995, -0.1) is inside structure 'lip'");
  std::string text = flume(kLip, kChamber);
  text.replace(text.find("x: 0.5}"), 7, "x: 0.995}");
  expect_refused(text, "gauge 'outside' at x = 0.995 is inside structure 'lip'");
}

TEST(HostileGeometry, NamesAndPolygonsBeyondTheLimitsAreRefused) {
  std::string text = flume(kLip, kChamber);
  expect_refused("name: .\n" + text.substr(text.find('\n') + 1), "case name '.' is not allowed");
  expect_refused("name: " + std::string(300, 'a') + "\n" + text.substr(text.find('\n') + 1), "over the limit of 128");
  std::string many = "  - {name: m, polygon: [";
  for (int k = 0; k < 201; ++k) {
    const double a = 2.0 * M_PI * k / 201;
    many += (k ? ", " : "") + std::string("[") + std::to_string(0.5 + 0.1 * std::cos(a)) + ", " +
            std::to_string(-0.25 + 0.1 * std::sin(a)) + "]";
  }
  expect_refused(flume(many + "]}\n" + kLip, kChamber), "a polygon needs 3 to 200 points");
}

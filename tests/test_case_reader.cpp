// io::read_case: a full case reads with the right values and defaults; every broken
// case in cases/invalid/ is reported with the right key, line and suggestion.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.hpp"
#include "fnpf/tank.hpp"
#include "io/case.hpp"
#include "sph/chamber.hpp"
#include "sph/flume.hpp"
#include "sph/ghost_boundary.hpp"
#include "sph/solver.hpp"
#include "sph/structure.hpp"

namespace {

using hywave::Diagnostic;
using hywave::InputError;
using hywave::io::Case;
using hywave::io::Override;
using hywave::io::read_case;
using hywave::io::read_case_text;

std::string invalid_case(const std::string& name) {
  return std::string(HYWAVE_SOURCE_DIR) + "/cases/invalid/" + name;
}

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.format() + "\n";
  return s;
}

// The diagnostics read_case throws for `path` (a test failure when it does not throw).
std::vector<Diagnostic> problems_of_file(const std::string& path,
                                         const std::vector<Override>& overrides = {}) {
  try {
    read_case(path, overrides);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << path << " was accepted; expected an InputError";
  return {};
}

std::vector<Diagnostic> problems_of_text(const std::string& text,
                                         const std::vector<Override>& overrides = {}) {
  try {
    read_case_text(text, "test.yaml", overrides);
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "the case was accepted; expected an InputError";
  return {};
}

const Diagnostic* with_key(const std::vector<Diagnostic>& ds, const std::string& key) {
  for (const auto& d : ds)
    if (d.key == key) return &d;
  return nullptr;
}

// One broken file, exactly one problem: at `key`, on `line`, message containing `text`.
void expect_single(const std::string& file, const std::string& key, int line,
                   const std::string& text) {
  SCOPED_TRACE(file);
  const auto ds = problems_of_file(invalid_case(file));
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, key) << dump(ds);
  EXPECT_EQ(ds[0].line, line) << dump(ds);
  EXPECT_GT(ds[0].column, 0) << dump(ds);
  EXPECT_EQ(ds[0].file, invalid_case(file));
  EXPECT_NE(ds[0].message.find(text), std::string::npos) << dump(ds);
}

// A coupled case with every section and most keys away from their defaults.
const char* const kFullCase = R"(
name: regular_wave_case1
gravity: 9.80
density: 1025.0
bathymetry:
  points: [[0, -0.66], [5, -0.66], [10, -0.34], [40, -0.34]]
  smoothing: 0.2
tank: {x_min: 0.0, x_max: 40.0}
time: {end: 30.0, dt: 0.001, cfl: 0.2}
initial: {type: still}
waves:
  type: stream_function
  height: 0.1
  period: 2.0
  x_ref: 1.0
  ramp_time: 4.0
  order: 24
  current: 0.05
fnpf:
  domains:
    - {x_min: 0.0, x_max: 19.6, nx: 900, nz: 10, sides: walls}
  order: 4
  sigma: clustered
  sigma_stretch: 2.0
  relaxation_zones:
    - {x_min: 0.0, x_max: 4.0, kind: generate}
    - {x_min: 15.0, x_max: 19.6, kind: coupling, relaxation_time: 0.1}
  solver: {tolerance: 1.0e-9, max_iterations: 40, restart: 15}
  time_step: 0.004
  courant: 0.8
  filter: {every: 10, half_width: 5, order: 3}
sph:
  x_min: 15.0
  x_max: 40.0
  dx: 0.01
  h_over_dx: 1.5
  kernel: wendland_c2
  c0: 30.0
  delta: 0.12
  alpha: 0.02
  damping_zones: [{x_min: 35.0, x_max: 40.0}]
  wave_maker: {type: piston, x: 15.5, order: 1}
coupling:
  source: fnpf
  current: 0.0
  regions: [{x_min: 15.0, x_max: 19.6}]
  beta: 3.0
gauges: [{name: g25, x: 25.0}, {name: g5, x: 5.0}]
probes: [{name: p1, x: 25.0, z: -0.2}]
output: {gauges_every: 0.02, fields_every: 0.5, progress_every: 5.0}
)";

// The smallest FNPF flume: only required keys.
const char* const kMinimalCase = R"(
name: minimal
water_depth: 0.5
tank: {x_min: 0, x_max: 10}
time: {end: 5}
fnpf:
  domains: [{x_min: 0, x_max: 10, nx: 101, nz: 8}]
)";

TEST(CaseReader, FullCaseReadsEverySection) {
  const Case c = read_case_text(kFullCase, "full.yaml");
  EXPECT_EQ(c.file, "full.yaml");
  EXPECT_EQ(c.name, "regular_wave_case1");
  EXPECT_DOUBLE_EQ(c.gravity, 9.80);
  EXPECT_DOUBLE_EQ(c.rho0, 1025.0);
  ASSERT_TRUE(c.bathymetry.has_value());
  EXPECT_EQ(c.bathymetry->points.size(), 4u);
  EXPECT_DOUBLE_EQ(c.bathymetry->smoothing, 0.2);
  EXPECT_DOUBLE_EQ(c.water_depth, 0.66);  // the deepest bed point
  EXPECT_DOUBLE_EQ(c.tank_x_min, 0.0);
  EXPECT_DOUBLE_EQ(c.tank_x_max, 40.0);
  EXPECT_DOUBLE_EQ(c.t_end, 30.0);
  ASSERT_TRUE(c.dt.has_value());
  EXPECT_DOUBLE_EQ(*c.dt, 0.001);
  EXPECT_DOUBLE_EQ(c.cfl, 0.2);
  EXPECT_EQ(hywave::io::word_of(c.initial), "still");

  ASSERT_TRUE(c.waves.has_value());
  EXPECT_EQ(c.waves->type, hywave::waves::WaveType::stream_function);
  EXPECT_DOUBLE_EQ(c.waves->height, 0.1);
  EXPECT_DOUBLE_EQ(c.waves->period, 2.0);
  EXPECT_DOUBLE_EQ(c.waves->x_ref, 1.0);
  EXPECT_EQ(c.waves->order, 24);
  EXPECT_DOUBLE_EQ(c.waves->current, 0.05);
  EXPECT_DOUBLE_EQ(c.ramp_time, 4.0);

  ASSERT_TRUE(c.fnpf.has_value());
  const auto& f = *c.fnpf;
  ASSERT_EQ(f.domains.size(), 1u);
  EXPECT_DOUBLE_EQ(f.domains[0].x_max, 19.6);
  EXPECT_EQ(f.domains[0].nx, 900);
  EXPECT_EQ(f.domains[0].nz, 10);
  EXPECT_EQ(hywave::io::word_of(f.domains[0].sides), "walls");
  EXPECT_EQ(f.order, 4);
  EXPECT_EQ(hywave::io::word_of(f.sigma), "clustered");
  EXPECT_DOUBLE_EQ(f.sigma_stretch, 2.0);
  ASSERT_EQ(f.relaxation_zones.size(), 2u);
  EXPECT_EQ(hywave::io::word_of(f.relaxation_zones[0].kind), "generate");
  EXPECT_DOUBLE_EQ(f.relaxation_zones[0].beta.value(), 3.5);  // default
  EXPECT_EQ(hywave::io::word_of(f.relaxation_zones[1].kind), "coupling");
  EXPECT_DOUBLE_EQ(f.relaxation_zones[1].relaxation_time.value(), 0.1);
  EXPECT_DOUBLE_EQ(f.tolerance, 1e-9);
  EXPECT_EQ(f.max_iterations, 40);
  EXPECT_EQ(f.restart, 15);
  ASSERT_TRUE(f.time_step_seconds.has_value());
  EXPECT_DOUBLE_EQ(*f.time_step_seconds, 0.004);
  EXPECT_DOUBLE_EQ(f.courant, 0.8);
  EXPECT_EQ(f.filter_every, 10);
  EXPECT_EQ(f.filter_half_width, 5);
  EXPECT_EQ(f.filter_order, 3);

  EXPECT_TRUE(c.sph.present);
  EXPECT_DOUBLE_EQ(c.sph.x_min, 15.0);
  EXPECT_DOUBLE_EQ(c.sph.dx, 0.01);
  EXPECT_DOUBLE_EQ(c.sph.h_over_dx, 1.5);
  EXPECT_EQ(hywave::io::word_of(c.sph.kernel), "wendland_c2");
  ASSERT_TRUE(c.sph.c0.has_value());
  EXPECT_DOUBLE_EQ(*c.sph.c0, 30.0);
  EXPECT_DOUBLE_EQ(c.sph.delta, 0.12);
  EXPECT_DOUBLE_EQ(c.sph.alpha.value(), 0.02);
  ASSERT_EQ(c.sph.damping_zones.size(), 1u);
  EXPECT_DOUBLE_EQ(c.sph.damping_zones[0][0], 35.0);
  EXPECT_TRUE(c.sph.wave_maker);
  EXPECT_EQ(hywave::io::word_of(c.sph.wave_maker_type), "piston");
  EXPECT_DOUBLE_EQ(c.sph.wave_maker_x, 15.5);
  EXPECT_EQ(c.sph.wave_maker_order, 1);

  EXPECT_TRUE(c.coupling.present);
  EXPECT_EQ(hywave::io::word_of(c.coupling.source), "fnpf");
  ASSERT_EQ(c.coupling.regions.size(), 1u);
  EXPECT_DOUBLE_EQ(c.coupling.regions[0][1], 19.6);
  EXPECT_DOUBLE_EQ(c.coupling.beta, 3.0);

  ASSERT_EQ(c.gauges.size(), 2u);
  EXPECT_EQ(c.gauges[1].name, "g5");
  EXPECT_DOUBLE_EQ(c.gauges[1].x, 5.0);
  ASSERT_EQ(c.probes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.probes[0].z, -0.2);
  EXPECT_DOUBLE_EQ(c.gauges_every, 0.02);
  EXPECT_DOUBLE_EQ(c.fields_every, 0.5);
  EXPECT_DOUBLE_EQ(c.progress_every, 5.0);
}

TEST(CaseReader, MinimalCaseGetsTheDefaults) {
  const Case c = read_case_text(kMinimalCase, "min.yaml");
  EXPECT_DOUBLE_EQ(c.gravity, 9.81);
  EXPECT_DOUBLE_EQ(c.rho0, 1000.0);
  EXPECT_DOUBLE_EQ(c.water_depth, 0.5);
  EXPECT_FALSE(c.bathymetry.has_value());
  EXPECT_FALSE(c.dt.has_value());
  EXPECT_DOUBLE_EQ(c.cfl, 0.25);
  EXPECT_EQ(hywave::io::word_of(c.initial), "still");
  EXPECT_FALSE(c.waves.has_value());
  ASSERT_TRUE(c.fnpf.has_value());
  EXPECT_EQ(c.fnpf->order, 6);
  EXPECT_EQ(hywave::io::word_of(c.fnpf->domains[0].sides), "walls");
  EXPECT_FALSE(c.fnpf->time_step_seconds.has_value());
  EXPECT_EQ(c.fnpf->max_iterations, 50);
  EXPECT_FALSE(c.sph.present);
  EXPECT_FALSE(c.coupling.present);
  EXPECT_TRUE(c.gauges.empty());
  EXPECT_DOUBLE_EQ(c.gauges_every, 0.01);
  EXPECT_DOUBLE_EQ(c.fields_every, 0.0);
  EXPECT_EQ(hywave::io::word_of(c.fields_format), "compressed");
  EXPECT_EQ(hywave::io::word_of(c.fields_precision), "single");
}

TEST(CaseReader, FieldsFormatIsCompressedBinaryOrAsciiInSingleOrDouble) {
  for (const char* f : {"compressed", "binary", "ascii"})
    EXPECT_EQ(hywave::io::word_of(read_case_text(kMinimalCase, "min.yaml", {{"output.fields_format", f}}).fields_format), f);
  EXPECT_EQ(hywave::io::word_of(
                read_case_text(kMinimalCase, "min.yaml", {{"output.fields_precision", "double"}}).fields_precision),
            "double");
  auto ds = problems_of_text(kMinimalCase, {{"output.fields_format", "base64"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "output.fields_format");
  EXPECT_NE(ds[0].message.find("choices: compressed, binary, ascii"), std::string::npos) << dump(ds);
  ds = problems_of_text(kMinimalCase, {{"output.fields_precision", "half"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_NE(ds[0].message.find("choices: single, double"), std::string::npos) << dump(ds);
}

TEST(CaseReader, IrregularAndStandingWaves) {
  const Case j = read_case_text(kMinimalCase, "j.yaml",
                                {{"waves", "{type: jonswap, hs: 0.15, tp: 2.0, gamma: 2.0, seed: 7, "
                                           "components: 128, f_min: 0.6, f_max: 2.5}"}});
  ASSERT_TRUE(j.waves.has_value());
  EXPECT_EQ(j.waves->type, hywave::waves::WaveType::jonswap);
  EXPECT_DOUBLE_EQ(j.waves->hs, 0.15);
  EXPECT_DOUBLE_EQ(j.waves->tp, 2.0);
  EXPECT_DOUBLE_EQ(j.waves->gamma, 2.0);
  EXPECT_EQ(j.waves->seed, 7u);
  EXPECT_EQ(j.waves->components, 128);
  EXPECT_DOUBLE_EQ(j.waves->f_min_factor, 0.6);
  EXPECT_DOUBLE_EQ(j.waves->f_max_factor, 2.5);

  const auto ds = problems_of_text(kMinimalCase, {{"waves", "{type: jonswap, hs: 0.15}"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "waves.tp");

  const Case s = read_case_text(kMinimalCase, "s.yaml",
                                {{"initial", "{type: standing_wave, amplitude: 0.01, wavelength: 2}"}});
  EXPECT_EQ(hywave::io::word_of(s.initial), "standing_wave");
  EXPECT_DOUBLE_EQ(s.standing_amplitude, 0.01);
  EXPECT_DOUBLE_EQ(s.standing_wavelength, 2.0);
  const auto ds2 = problems_of_text(kMinimalCase, {{"initial.type", "standing_wave"}});
  EXPECT_NE(with_key(ds2, "initial.amplitude"), nullptr) << dump(ds2);
  EXPECT_NE(with_key(ds2, "initial.wavelength"), nullptr) << dump(ds2);
}

TEST(CaseReader, BedIsFlatOrPiecewiseLinear) {
  const Case flat = read_case_text(kMinimalCase, "min.yaml");
  EXPECT_DOUBLE_EQ(flat.bed(3.0), -0.5);
  const Case c = read_case_text(kFullCase, "full.yaml");
  EXPECT_DOUBLE_EQ(c.bed(5.0), -0.66);
  EXPECT_NEAR(c.bed(7.5), -0.5, 1e-12);  // halfway down the slope 5..10
  EXPECT_DOUBLE_EQ(c.bed(30.0), -0.34);
  EXPECT_DOUBLE_EQ(c.bed(-1.0), -0.66);  // constant beyond the points
  EXPECT_DOUBLE_EQ(c.bed(45.0), -0.34);
}

// ---------------------------------------------------------------- cases/invalid

TEST(CaseReaderInvalid, UnknownKeySuggestsTheValidOne) {
  expect_single("unknown_key.yaml", "fnpf.domains[0].side", 15, "did you mean 'sides'?");
  const auto ds = problems_of_file(invalid_case("unknown_key.yaml"));
  ASSERT_FALSE(ds.empty());
  EXPECT_NE(ds[0].message.find("valid keys: x_min, x_max, nx, nz, sides"), std::string::npos)
      << dump(ds);
}

TEST(CaseReaderInvalid, MisspelledKindSuggestsTheChoice) {
  expect_single("misspelled_kind.yaml", "fnpf.relaxation_zones[1].kind", 19,
                "did you mean 'absorb'?");
  const auto ds = problems_of_file(invalid_case("misspelled_kind.yaml"));
  ASSERT_FALSE(ds.empty());
  EXPECT_NE(ds[0].message.find("choices: generate, absorb, coupling"), std::string::npos);
}

TEST(CaseReaderInvalid, WrongType) {
  expect_single("wrong_type.yaml", "time.end", 7, "expected a number, got '30 s'");
}

TEST(CaseReaderInvalid, NegativeDepth) {
  expect_single("negative_depth.yaml", "water_depth", 5, "must be > 0, got -0.66");
}

TEST(CaseReaderInvalid, ZoneOutsideTheDomain) {
  expect_single("zone_outside_domain.yaml", "fnpf.relaxation_zones[1]", 19,
                "does not lie inside an FNPF domain");
}

TEST(CaseReaderInvalid, DomainOutsideTheTank) {
  expect_single("domain_outside_tank.yaml", "fnpf.domains[0]", 15, "outside the tank [0, 40]");
}

TEST(CaseReaderInvalid, TooFewGridPointsForTheStencil) {
  expect_single("too_few_points.yaml", "fnpf.domains[0].nx", 15,
                "too few grid points for the order-6 stencil: need nx ≥ 7");
}

TEST(CaseReaderInvalid, StencilNeedsOrderPlusOnePoints) {
  const auto ds = problems_of_file(invalid_case("too_few_points.yaml"), {{"fnpf.domains.0.nx", "6"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].file, "--set");
  EXPECT_NE(ds[0].message.find("need nx ≥ 7, got 6"), std::string::npos) << dump(ds);
  EXPECT_EQ(read_case(invalid_case("too_few_points.yaml"), {{"fnpf.domains.0.nx", "7"}})
                .fnpf->domains[0].nx, 7);
  EXPECT_NO_THROW(read_case(invalid_case("too_few_points.yaml"), {{"fnpf.order", "4"}}));
}

TEST(CaseReaderInvalid, MissingRequiredKey) {
  expect_single("missing_required.yaml", "fnpf.domains[0].nz", 15,
                "missing required key 'nz' in fnpf.domains[0]");
}

TEST(CaseReaderInvalid, OverlappingZones) {
  expect_single("overlapping_zones.yaml", "fnpf.relaxation_zones[1]", 19,
                "overlaps fnpf.relaxation_zones[0]");
}

TEST(CaseReaderInvalid, NonMonotonicBathymetry) {
  expect_single("nonmonotonic_bathymetry.yaml", "bathymetry.points[3]", 10,
                "strictly increasing: x = 20 follows x = 25");
}

TEST(CaseReaderInvalid, GaugeOutsideTheDomain) {
  expect_single("gauge_outside_domain.yaml", "gauges[1].x", 23,
                "'g35' at x = 35 is outside every FNPF domain ([0, 30])");
}

TEST(CaseReaderInvalid, MultipleErrorsAreAllReported) {
  const auto ds = problems_of_file(invalid_case("multiple_errors.yaml"));
  ASSERT_EQ(ds.size(), 5u) << dump(ds);
  struct Expect {
    std::string key;
    int line;
    std::string text;
  };
  const std::vector<Expect> expected = {
      {"gravty", 4, "did you mean 'gravity'?"},
      {"time.cfl", 7, "must be in (0, 1], got 1.5"},
      {"fnpf.domains[0].nz", 15, "need nz ≥ 3"},
      {"fnpf.relaxation_zones[1].kind", 19, "did you mean 'absorb'?"},
      {"gauges[1].name", 23, "duplicate gauge name 'g10'"},
  };
  for (std::size_t i = 0; i < expected.size(); ++i) {  // sorted by line
    EXPECT_EQ(ds[i].key, expected[i].key) << dump(ds);
    EXPECT_EQ(ds[i].line, expected[i].line) << dump(ds);
    EXPECT_NE(ds[i].message.find(expected[i].text), std::string::npos) << dump(ds);
  }
}

TEST(CaseReaderInvalid, EveryFileIsRejected) {
  for (const char* f : {"unknown_key.yaml", "misspelled_kind.yaml", "wrong_type.yaml",
                        "negative_depth.yaml", "zone_outside_domain.yaml",
                        "domain_outside_tank.yaml", "too_few_points.yaml", "missing_required.yaml",
                        "overlapping_zones.yaml", "nonmonotonic_bathymetry.yaml",
                        "gauge_outside_domain.yaml", "breaking_wave.yaml", "multiple_errors.yaml",
                        "body_overlaps_structure.yaml"})
    EXPECT_THROW(read_case(invalid_case(f)), InputError) << f;
}

// ---------------------------------------------------------------- other problems

TEST(CaseReader, ChoiceSuggestion) {
  const auto ds = problems_of_text(kFullCase, {{"sph.kernel", "wendland"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "sph.kernel");
  EXPECT_NE(ds[0].message.find("'wendland' is not a valid kernel; did you mean 'wendland_c2'? "
                               "choices: gaussian, wendland_c2"),
            std::string::npos)
      << dump(ds);
}

TEST(CaseReader, TypeMessages) {
  const auto ds = problems_of_text(R"(
name: t
water_depth: 0.5
tank: {x_min: 0, x_max: 10}
time: {end: 5, dt: aut}
fnpf:
  domains: [{x_min: 0, x_max: 10, nx: 100.5, nz: 8}]
bathymetry: {points: [0, 1]}
)");
  ASSERT_EQ(ds.size(), 4u) << dump(ds);
  EXPECT_NE(with_key(ds, "time.dt"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "time.dt")->message.find("did you mean 'auto'"), std::string::npos);
  EXPECT_EQ(with_key(ds, "time.dt")->line, 5);
  ASSERT_NE(with_key(ds, "fnpf.domains[0].nx"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "fnpf.domains[0].nx")->message.find("expected an integer, got '100.5'"),
            std::string::npos);
  ASSERT_NE(with_key(ds, "bathymetry.points[0]"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "bathymetry.points[0]")->message.find("expected a list of [x, z] pairs"),
            std::string::npos);
}

TEST(CaseReader, YamlSyntaxErrorIsLocated) {
  const auto ds = problems_of_text("name: a\ntank: {x_min: 0, x_max: 10\ntime: {end: 1}\n");
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_NE(ds[0].message.find("YAML syntax error"), std::string::npos);
  EXPECT_GT(ds[0].line, 0);
  EXPECT_EQ(ds[0].file, "test.yaml");
}

TEST(CaseReader, MissingFileAndEmptyFile) {
  const auto ds = problems_of_file("/nonexistent/hywave/case.yaml");
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].file, "/nonexistent/hywave/case.yaml");
  EXPECT_NE(ds[0].message.find("cannot open"), std::string::npos);
  const auto empty = problems_of_text("");
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_NE(empty[0].message.find("empty"), std::string::npos);
}

TEST(CaseReader, CrossSectionChecks) {
  const auto ds = problems_of_text(R"(name: x
water_depth: 0.5
tank: {x_min: 0, x_max: 10}
time: {end: 5}
initial: {type: waves}
coupling: {source: fnpf, regions: [{x_min: 1, x_max: 2}]}
gauges: [{name: "bad name", x: 1}]
)");
  EXPECT_NE(with_key(ds, ""), nullptr) << dump(ds);  // nothing to run
  EXPECT_NE(with_key(ds, "initial.type"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "coupling"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "coupling.source"), nullptr) << dump(ds);
  ASSERT_NE(with_key(ds, "gauges[0].name"), nullptr) << dump(ds);
  EXPECT_EQ(with_key(ds, "gauges[0].name")->line, 7);
  EXPECT_EQ(ds.size(), 5u) << dump(ds);
}

TEST(CaseReader, BathymetryMustCoverTheTankAndStayBelowWater) {
  const auto ds = problems_of_text(kMinimalCase, {{"bathymetry", "{points: [[1, -0.5], [10, -0.5]]}"}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "bathymetry.points");  // starts at x = 1 > tank x_min = 0
  EXPECT_NE(ds[0].message.find("covers x in [1, 10] but the tank spans [0, 10]"), std::string::npos);
  const auto dry = problems_of_text(kMinimalCase,
                                    {{"bathymetry", "{points: [[0, -0.5], [5, 0.1], [10, -0.5]]}"}});
  ASSERT_EQ(dry.size(), 1u) << dump(dry);
  EXPECT_EQ(dry[0].key, "bathymetry.points[1]");
  EXPECT_NE(dry[0].message.find("at or above still water"), std::string::npos);
}

TEST(CaseReaderInvalid, WaveBeyondBreaking) {
  // make_wave_theory rejects the wave; its message comes back located at waves.height.
  expect_single("breaking_wave.yaml", "waves.height", 10, "cannot build the stokes2 wave theory");
}

// ---------------------------------------------------------------- --set

TEST(CaseReaderOverrides, ValuesAndIndexPaths) {
  const Case c = read_case_text(kFullCase, "full.yaml",
                                {{"fnpf.domains.0.nx", "1200"},
                                 {"time.dt", "auto"},
                                 {"sph.kernel", "gaussian"},
                                 {"gauges", "[{name: a, x: 1.5}]"},
                                 {"fnpf.solver.tolerance", "1e-6"},
                                 {"output.fields_every", "0"}});
  EXPECT_EQ(c.fnpf->domains[0].nx, 1200);
  EXPECT_FALSE(c.dt.has_value());
  EXPECT_EQ(hywave::io::word_of(c.sph.kernel), "gaussian");
  ASSERT_EQ(c.gauges.size(), 1u);
  EXPECT_EQ(c.gauges[0].name, "a");
  EXPECT_DOUBLE_EQ(c.fnpf->tolerance, 1e-6);
  EXPECT_DOUBLE_EQ(c.fields_every, 0.0);
}

TEST(CaseReader, ReturnCurrentDefaultsOnWithTheWavePeriodAsItsWindow) {
  // kFullCase: regular waves of T = 2 s
  Case c = read_case_text(kFullCase, "full.yaml");
  EXPECT_TRUE(c.coupling.return_current);
  EXPECT_DOUBLE_EQ(c.coupling.return_current_window.value(), 2.0);
  c = read_case_text(kFullCase, "full.yaml",
                     {{"coupling.return_current", "false"}, {"coupling.return_current_window", "6"}});
  EXPECT_FALSE(c.coupling.return_current);
  EXPECT_DOUBLE_EQ(c.coupling.return_current_window.value(), 6.0);
  c = read_case_text(kFullCase, "full.yaml",
                     {{"waves", "{type: jonswap, hs: 0.1, tp: 1.8, seed: 1, components: 32}"}});
  EXPECT_DOUBLE_EQ(c.coupling.return_current_window.value(), 9.0);  // 5 T_p
  const auto ds = problems_of_text(kFullCase, {{"coupling.return_current", "maybe"},
                                               {"coupling.return_current_window", "-1"}});
  ASSERT_EQ(ds.size(), 2u) << dump(ds);
  EXPECT_NE(with_key(ds, "coupling.return_current"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "coupling.return_current_window"), nullptr) << dump(ds);
}

namespace {

// A choice key of the full case: its default, another value taken, an unknown one refused
// with a diagnostic on the key.
template <class E>
void expect_choice(const std::string& key, E hywave::io::CouplingSettings::*field,
                   const std::string& dflt, const std::string& other, const std::string& bad) {
  Case c = read_case_text(kFullCase, "full.yaml");
  EXPECT_EQ(hywave::io::word_of(c.coupling.*field), dflt);
  c = read_case_text(kFullCase, "full.yaml", {{key, other}});
  EXPECT_EQ(hywave::io::word_of(c.coupling.*field), other);
  const auto ds = problems_of_text(kFullCase, {{key, bad}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_NE(with_key(ds, key), nullptr) << dump(ds);
}

// a true | false key of coupling: its default, the other value, and a bad one refused
void expect_flag(const std::string& key, bool hywave::io::CouplingSettings::*field, bool dflt,
                 const std::string& bad) {
  Case c = read_case_text(kFullCase, "full.yaml");
  EXPECT_EQ(c.coupling.*field, dflt);
  c = read_case_text(kFullCase, "full.yaml", {{key, dflt ? "false" : "true"}});
  EXPECT_EQ(c.coupling.*field, !dflt);
  const auto ds = problems_of_text(kFullCase, {{key, bad}});
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_NE(with_key(ds, key), nullptr) << dump(ds);
}

}  // namespace

TEST(CaseReader, OpenFitIsTheQuadraticMlsUnlessChosen) {
  expect_choice("coupling.open_fit", &hywave::io::CouplingSettings::open_fit, "quadratic", "shepard", "cubic");
}

TEST(CaseReader, OpenInflowIsByRowsUnlessChosen) {
  expect_choice("coupling.open_inflow", &hywave::io::CouplingSettings::open_inflow, "rows", "segments", "buffer");
}

TEST(CaseReader, RelaxWIsOffUnlessChosen) {
  expect_flag("coupling.relax_w", &hywave::io::CouplingSettings::relax_w, false, "yes please");
}

TEST(CaseReader, SurfaceParticlesAreOnUnlessSwitchedOff) {
  expect_flag("coupling.surface_particles", &hywave::io::CouplingSettings::surface_particles, true, "off");
}

TEST(CaseReaderOverrides, NewKeysAndSections) {
  const Case c = read_case_text(kMinimalCase, "min.yaml",
                                {{"waves.height", "0.05"},
                                 {"waves.period", "1.5"},
                                 {"fnpf.relaxation_zones", "[{x_min: 0, x_max: 2, kind: generate}]"},
                                 {"fnpf.domains.0.sides", "periodic"}});
  ASSERT_TRUE(c.waves.has_value());
  EXPECT_DOUBLE_EQ(c.waves->height, 0.05);
  EXPECT_EQ(c.fnpf->relaxation_zones.size(), 1u);
  EXPECT_EQ(hywave::io::word_of(c.fnpf->domains[0].sides), "periodic");
}

TEST(CaseReaderOverrides, FixesABrokenFile) {
  const Case c = read_case(invalid_case("negative_depth.yaml"), {{"water_depth", "0.66"}});
  EXPECT_DOUBLE_EQ(c.water_depth, 0.66);
}

TEST(CaseReaderOverrides, BadPathsAreReportedAsSet) {
  const auto ds = problems_of_text(kFullCase, {{"fnpf.domains.3.nx", "900"},
                                               {"name.first", "x"},
                                               {"fnpf.domains.x.nx", "9"},
                                               {"time.end", "[1, 2"}});
  ASSERT_EQ(ds.size(), 4u) << dump(ds);
  for (const auto& d : ds) {
    EXPECT_EQ(d.file, "--set") << dump(ds);
    EXPECT_EQ(d.line, 0);
  }
  ASSERT_NE(with_key(ds, "fnpf.domains.3.nx"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "fnpf.domains.3.nx")->message.find("past the end of fnpf.domains"),
            std::string::npos);
  EXPECT_NE(with_key(ds, "name.first"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "fnpf.domains.x.nx"), nullptr) << dump(ds);
  EXPECT_NE(with_key(ds, "time.end"), nullptr) << dump(ds);
}

TEST(CaseReaderOverrides, BadValuesAndUnknownKeysFromSetNameSet) {
  const auto ds = problems_of_text(kFullCase, {{"fnpf.ordr", "4"},
                                               {"fnpf.domains.0.nx", "3"},
                                               {"sph.dx", "-1"}});
  ASSERT_EQ(ds.size(), 3u) << dump(ds);
  const Diagnostic* unknown = with_key(ds, "fnpf.ordr");
  ASSERT_NE(unknown, nullptr) << dump(ds);
  EXPECT_EQ(unknown->file, "--set");
  EXPECT_NE(unknown->message.find("did you mean 'order'?"), std::string::npos);
  ASSERT_NE(with_key(ds, "fnpf.domains[0].nx"), nullptr) << dump(ds);
  EXPECT_EQ(with_key(ds, "fnpf.domains[0].nx")->file, "--set");
  ASSERT_NE(with_key(ds, "sph.dx"), nullptr) << dump(ds);
  EXPECT_EQ(with_key(ds, "sph.dx")->file, "--set");
}

}  // namespace

TEST(CaseChecks, SphDomainMustBeAWholeNumberOfParticleSpacingsNextToAWall) {
  // 7 m at dx = 0.03 leaves the last column 0.025 m (not dx/2) off the right wall
  const std::string base = R"(
name: t
water_depth: 0.6
tank: {x_min: 0, x_max: 12}
time: {end: 1}
sph: {x_min: 5.0, x_max: 12.0, dx: 0.03}
)";
  const auto ds = problems_of_text(base);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "sph.dx");
  EXPECT_NE(ds[0].message.find("sph.x_max = 11.99"), std::string::npos) << dump(ds);
  EXPECT_NO_THROW(read_case_text(base, "t.yaml", {{"sph.dx", "0.025"}}));
  // an open right end has no wall to fit
  EXPECT_NO_THROW(read_case_text(
      base + "coupling: {source: still, regions: [{x_min: 11, x_max: 12}]}\n", "t.yaml"));
  // the depth too: 0.5 m is 16.67 spacings of 0.03 m, and the water would stand high
  const auto dd = problems_of_text(base, {{"water_depth", "0.5"}, {"sph.x_max", "11.99"}});
  ASSERT_EQ(dd.size(), 1u) << dump(dd);
  EXPECT_NE(dd[0].message.find("still-water depth 0.5 m"), std::string::npos) << dump(dd);
}

TEST(CaseChecks, FnpfDomainEndsWhereTheSphTakesOver) {
  const std::string text = R"(
name: t
water_depth: 0.5
tank: {x_min: 0, x_max: 5}
time: {end: 1}
fnpf: {domains: [{x_min: 0.0, x_max: 4.0, nx: 81, nz: 6}]}
sph: {x_min: 2.0, x_max: 5.0, dx: 0.05}
coupling: {source: fnpf, regions: [{x_min: 2.0, x_max: 3.0}]}
)";
  const auto ds = problems_of_text(text);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "coupling.regions[0]");
  EXPECT_NE(ds[0].message.find("must end at this coupling region's SPH side, x = 3"),
            std::string::npos) << dump(ds);
  EXPECT_NO_THROW(read_case_text(text, "t.yaml", {{"fnpf.domains.0.x_max", "3.0"},
                                                  {"fnpf.domains.0.nx", "61"}}));
  // or go on past L_b into an absorbing zone at its end
  EXPECT_NO_THROW(read_case_text(
      text, "t.yaml", {{"fnpf.relaxation_zones", "[{x_min: 3.0, x_max: 4.0, kind: absorb}]"}}));
  // an absorbing zone that does not reach the domain's end leaves its wall
  EXPECT_EQ(problems_of_text(text, {{"fnpf.relaxation_zones",
                                     "[{x_min: 3.0, x_max: 3.5, kind: absorb}]"}}).size(), 1u);
}

TEST(CaseChecks, CouplingRegionMustLieOverFlatBed) {
  // the region 6.65-9 m of the paper's bar layout sits on the 1:20 slope (6-12 m); the
  // open zone's particles are filled from one bed level
  const std::string text = R"(
name: t
bathymetry: {points: [[0.0, -0.4], [6.0, -0.4], [12.0, -0.1], [14.0, -0.1], [17.0, -0.4], [20.0, -0.4]]}
tank: {x_min: 0, x_max: 20}
time: {end: 1}
fnpf: {domains: [{x_min: 0.0, x_max: 9.0, nx: 181, nz: 6}]}
sph: {x_min: 6.65, x_max: 19.99, dx: 0.02}
coupling: {source: fnpf, regions: [{x_min: 6.65, x_max: 9.0}]}
)";
  const auto ds = problems_of_text(text);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, "coupling.regions[0]");
  EXPECT_NE(ds[0].message.find("sloping bed"), std::string::npos) << dump(ds);
  // on the flat bed before the slope it is accepted
  EXPECT_NO_THROW(read_case_text(text, "t.yaml",
                                 {{"sph.x_min", "3.65"}, {"coupling.regions.0.x_min", "3.65"},
                                  {"coupling.regions.0.x_max", "6.0"},
                                  {"fnpf.domains.0.x_max", "6.0"}, {"fnpf.domains.0.nx", "121"}}));
}

// sph.settle_time runs the SPH before t = 0: only from still water, and only where what
// drives the SPH (a paddle, an analytic far field) is still before t = 0, i.e. ramped.
TEST(CaseChecks, SettlingNeedsAStillStartAndARampedDrive) {
  const std::string base = R"(
name: t
water_depth: 0.6
tank: {x_min: 0, x_max: 12}
time: {end: 1}
sph: {x_min: 6.0, x_max: 12.0, dx: 0.03, settle_time: 2.0}
)";
  EXPECT_NO_THROW(read_case_text(base, "t.yaml"));
  const auto ds = problems_of_text(base, {{"initial.type", "standing_wave"},
                                          {"initial.amplitude", "0.01"},
                                          {"initial.wavelength", "12"}});
  const Diagnostic* d = with_key(ds, "sph.settle_time");
  ASSERT_NE(d, nullptr) << dump(ds);
  EXPECT_NE(d->message.find("'standing_wave' would be lost"), std::string::npos) << dump(ds);
  // waves fed by theory through an open end: with the waves' ramp fine, without refused
  const std::string fed = base +
      "waves: {type: linear, height: 0.05, period: 2.0, ramp_time: 2.0}\n"
      "coupling: {source: theory, regions: [{x_min: 6.0, x_max: 8.0}]}\n";
  EXPECT_NO_THROW(read_case_text(fed, "t.yaml"));
  const auto dr = problems_of_text(fed, {{"waves.ramp_time", "0"}});
  ASSERT_EQ(dr.size(), 1u) << dump(dr);
  EXPECT_EQ(dr[0].key, "sph.settle_time");
  EXPECT_NE(dr[0].message.find("waves.ramp_time"), std::string::npos) << dump(dr);
  // a current has no ramp unless given one
  const std::string current = base + "coupling: {source: current, current: 0.1, regions: "
                                     "[{x_min: 6.0, x_max: 8.0}]}\n";
  const auto dc = problems_of_text(current);
  ASSERT_EQ(dc.size(), 1u) << dump(dc);
  EXPECT_NE(dc[0].message.find("coupling.ramp_time"), std::string::npos) << dump(dc);
  EXPECT_NO_THROW(read_case_text(current, "t.yaml", {{"coupling.ramp_time", "1.0"}}));
}

TEST(CaseReader, PhysicsHashIgnoresKeyOrderEndTimeAndCheckpointKeysOnly) {
  const std::string a = "name: h\nwater_depth: 0.5\ntank: {x_min: 0.0, x_max: 2.0}\ntime: {end: 1.0}\n"
                        "fnpf: {domains: [{x_min: 0.0, x_max: 2.0, nx: 41, nz: 6}]}\n";
  const std::string b = "tank: {x_max: 2.0, x_min: 0.0}\nname: h\nfnpf: {domains: [{nz: 6, nx: 41, "
                        "x_min: 0.0, x_max: 2.0}]}\ntime: {end: 3.0}\nwater_depth: 0.5\n";
  const auto h = [](const std::string& text, std::vector<hywave::io::Override> o = {}) {
    return hywave::io::read_case_text(text, "inline", o).physics_hash;
  };
  EXPECT_EQ(h(a), h(b));  // key order and time.end
  EXPECT_EQ(h(a), h(a, {{"output.checkpoint_wall", "5"}, {"output.progress_every", "1"}}));
  // the fields' format changes no value (a run may go on in the other one)
  EXPECT_EQ(h(a), h(a, {{"output.fields_format", "ascii"}}));
  EXPECT_EQ(h(a), h(a, {{"output.fields_format", "binary"}}));
  EXPECT_NE(h(a), h(a, {{"fnpf.order", "4"}}));
  EXPECT_NE(h(a), h(a, {{"output.gauges_every", "0.02"}}));  // the steps land on output times
}

// Compressible chamber air (and the level's samples and the flux's filter): read with a
// linear or quadratic PTO, refused (at the key)
// where the PTO fixes the pressure or K = 0 leaves the chamber open.
TEST(CaseReaderInvalid, CompressibleAirNeedsAPtoThatPassesAir) {
  auto chamber_case = [](const std::string& pto) {
    return std::string(R"(
name: owc
water_depth: 0.5
tank: {x_min: 0.0, x_max: 1.5}
time: {end: 1.0}
sph: {x_min: 0.0, x_max: 1.5, dx: 0.02}
structures:
  - {name: lip, polygon: [[0.96, -0.24], [1.02, -0.24], [1.02, 0.2], [0.96, 0.2]]}
chambers:
  - {name: owc, x_min: 1.02, x_max: 1.5, ceiling: 0.2, pto: )") + pto +
           ", samples: 9, filter_time: 0.02, air: {compressible: true, p_atm: 101325, gamma: 1.4}}\n";
  };
  const Case ok = read_case_text(chamber_case("{type: quadratic, opening_ratio: 0.007}"), "owc.yaml");
  ASSERT_EQ(ok.chambers.size(), 1u);
  EXPECT_TRUE(ok.chambers[0].compressible);
  EXPECT_EQ(ok.chambers[0].samples, 9);
  EXPECT_DOUBLE_EQ(ok.chambers[0].filter_time, 0.02);
  EXPECT_NO_THROW(read_case_text(chamber_case("{type: linear, coefficient: 3000}"), "owc.yaml"));
  for (const char* bad : {"{type: constant, pressure: 200}", "{type: open}", "{type: linear, coefficient: 0}"}) {
    const auto ds = problems_of_text(chamber_case(bad));
    ASSERT_EQ(ds.size(), 1u) << bad << "\n" << dump(ds);
    EXPECT_EQ(ds[0].key, "chambers[0].air.compressible") << dump(ds);
  }
}

// A structure may stand on a flat bed (an edge along it), as an OWC's front wall does; one
// that dips below the bed, stands where the bed is not flat a support either side, hangs
// within a support of it, or rises less than a support from it, is refused. So is a face
// in the water between the SPH lattice's lines.
TEST(CaseReaderInvalid, StructuresStandOnAFlatBedOrStayClearOfIt) {
  auto wall = [](const std::string& polygon, const std::string& bed = "water_depth: 0.5") {
    return bed + R"(
name: wall
tank: {x_min: 0.0, x_max: 2.0}
time: {end: 1.0}
sph: {x_min: 0.0, x_max: 2.0, dx: 0.02}
structures:
  - {name: wall, polygon: )" + polygon + "}\n";
  };
  EXPECT_NO_THROW(read_case_text(wall("[[0.96, -0.5], [1.02, -0.5], [1.02, -0.2], [0.96, -0.2]]"), "w.yaml"));
  // the foot on the flat bed, the slope starting within a support (0.08 m) of it
  const std::string slope = "bathymetry: {points: [[0.0, -0.5], [1.06, -0.5], [2.0, -0.3]]}";
  for (const auto& [poly, bed] : std::vector<std::pair<std::string, std::string>>{
           {"[[0.96, -0.52], [1.02, -0.52], [1.02, -0.2], [0.96, -0.2]]", "water_depth: 0.5"},
           {"[[0.96, -0.48], [1.02, -0.48], [1.02, -0.2], [0.96, -0.2]]", "water_depth: 0.5"},
           {"[[0.96, -0.5], [1.02, -0.5], [1.02, -0.46], [0.96, -0.46]]", "water_depth: 0.5"},  // a sill 2 dx high
           {"[[0.96, -0.5], [1.02, -0.5], [1.02, -0.2], [0.96, -0.2]]", slope}}) {
    const auto ds = problems_of_text(wall(poly, bed));
    ASSERT_EQ(ds.size(), 1u) << poly << "\n" << dump(ds);
    EXPECT_EQ(ds[0].key, "structures[0].polygon") << dump(ds);
  }
  const auto ds = problems_of_text(wall("[[0.96, -0.5], [1.02, -0.5], [1.02, -0.21], [0.96, -0.21]]"));
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_NE(ds[0].message.find("lies between the SPH lattice's lines"), std::string::npos) << dump(ds);
}

// The case's defaults are the models' own: a key left out of a case gives the model what
// it would take by itself (docs/case-format.md lists them once).
TEST(CaseReader, DefaultsAreTheModelsDefaults) {
  const hywave::io::Case c;
  const hywave::io::SphSettings s;
  const hywave::sph::SolverConfig sc;
  EXPECT_EQ(c.rho0, sc.rho0);
  EXPECT_EQ(-c.gravity, sc.gz);
  EXPECT_EQ(c.cfl, sc.cfl);
  EXPECT_EQ(s.h_over_dx, sc.h_over_dx);
  EXPECT_EQ(s.cfl_advection, sc.cfl_advection);
  EXPECT_EQ(s.cfl_acoustic, sc.cfl_acoustic);
  EXPECT_EQ(s.delta, sc.delta);
  EXPECT_EQ(s.riemann_limiter, sc.riemann_limiter);
  EXPECT_EQ(s.alpha.value_or(hywave::sph::default_alpha(sc.viscosity)), sc.alpha);
  EXPECT_EQ(s.scheme == hywave::io::SphScheme::dual, sc.scheme == hywave::sph::Scheme::dual);
  EXPECT_EQ(s.kernel == hywave::io::SphKernel::gaussian, sc.kernel == hywave::sph::KernelType::gaussian);
  EXPECT_EQ(s.viscosity == hywave::io::SphViscosity::artificial,
            sc.viscosity == hywave::sph::Viscosity::artificial);
  EXPECT_EQ(sc.viscosity, hywave::sph::RhsParams{}.viscosity);
  EXPECT_EQ(sc.alpha, hywave::sph::RhsParams{}.alpha);
  const hywave::sph::FlumeConfig fc;
  EXPECT_EQ(s.surface_reading == hywave::io::SurfaceReading::fraction,
            fc.surface_reading == hywave::sph::SurfaceReading::fraction);
  EXPECT_EQ(s.ghost_interpolation == hywave::io::GhostInterpolation::mls, fc.ghost_mls);
  EXPECT_EQ(fc.ghost_mls, hywave::sph::GhostSettings{}.mls);
  EXPECT_EQ(fc.ghost_mls, hywave::sph::StructureSettings{}.mls);
  const hywave::io::FnpfSettings f;
  const hywave::fnpf::TankConfig tc;
  EXPECT_EQ(f.order, tc.order);
  EXPECT_EQ(f.sigma_stretch, tc.stretch);
  EXPECT_EQ(f.sigma == hywave::io::SigmaSpacing::clustered, tc.clustered);
  EXPECT_EQ(f.tolerance, tc.solver.tolerance);
  EXPECT_EQ(f.max_iterations, tc.solver.max_iterations);
  EXPECT_EQ(f.restart, tc.solver.restart);
  EXPECT_EQ(f.filter_every, tc.filter_every);
  EXPECT_EQ(f.filter_half_width, tc.filter_half_width);
  EXPECT_EQ(f.filter_order, tc.filter_order);
  EXPECT_EQ(c.gravity, tc.gravity);
  const hywave::io::Chamber ch;
  const hywave::sph::ChamberConfig cc;
  EXPECT_EQ(ch.pto == hywave::io::ChamberPto::open, cc.pto == hywave::sph::ChamberConfig::Pto::open);
  EXPECT_EQ(ch.discharge_coefficient, cc.discharge_coefficient);
  EXPECT_EQ(ch.p_atm, cc.p_atm);
  EXPECT_EQ(ch.gamma, cc.gamma);
  EXPECT_EQ(ch.samples, cc.samples);
  EXPECT_EQ(ch.filter_time, cc.filter_time);
  EXPECT_EQ(ch.compressible, cc.compressible);
}

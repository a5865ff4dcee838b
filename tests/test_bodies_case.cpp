// The case file's bodies (docs/case-format.md, "Bodies"): a body reads into io::Case and
// converts to sph::RigidBodyConfig with the model's defaults; every motion form reads; the
// checks refuse what the moving ghosts could not hold, each at its key; `run` stops before
// it starts, `check` passes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/bodies_config.hpp"
#include "cli_run.hpp"
#include "core/error.hpp"
#include "io/case.hpp"
#include "sph/rigid_body.hpp"

namespace {

using hywave::Diagnostic;
using hywave::InputError;
using hywave::io::BodyMotion;
using hywave::io::Case;
using hywave::io::read_case;
using hywave::io::read_case_text;
namespace fs = std::filesystem;

// A closed SPH tank 2 m long, 0.5 m deep, dx = 0.01 (Gaussian kernel: support 3 h = 0.0399 m)
const std::string kTank = R"(
name: bodies
water_depth: 0.5
tank: {x_min: 0, x_max: 2}
time: {end: 1}
sph: {x_min: 0, x_max: 2, dx: 0.01}
)";

// A rectangle 0.3 m x 0.2 m about (1, 0), counter-clockwise
const std::string kBox = "[[0.85, -0.1], [1.15, -0.1], [1.15, 0.1], [0.85, 0.1]]";

std::string dump(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += d.format() + "\n";
  return s;
}

std::vector<Diagnostic> problems(const std::string& text) {
  try {
    read_case_text(text, "test.yaml");
  } catch (const InputError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "the case was accepted; expected an InputError:\n" << text;
  return {};
}

// Exactly one problem, at `key`, located on a line, its message containing `what`
void expect_one(const std::string& text, const std::string& key, const std::string& what) {
  SCOPED_TRACE(key);
  const auto ds = problems(text);
  ASSERT_EQ(ds.size(), 1u) << dump(ds);
  EXPECT_EQ(ds[0].key, key) << dump(ds);
  EXPECT_GT(ds[0].line, 0) << dump(ds);
  EXPECT_NE(ds[0].message.find(what), std::string::npos) << dump(ds);
}

std::string one_body(const std::string& entry) { return kTank + "bodies:\n  - " + entry + "\n"; }
std::string box_with(const std::string& keys) {
  return one_body("{name: box, polygon: " + kBox + ", density: 500, " + keys + "}");
}

// A folder of its own for the files a test writes, removed at the end
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("hywave_bodies_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return (path / name).string();
  }
};

}  // namespace

TEST(BodiesCase, FullEntryReadsAndConvertsWithTheModelsDefaults) {
  const Case c = read_case_text(kTank + R"(
bodies:
  - name: box
    polygon: [[0.85, -0.1], [1.15, -0.1], [1.15, 0.1], [0.85, 0.1]]
    density: 500
    motion: heave
    pto: {damping: 12.5, stiffness: 40}
    moorings: [{anchor: [1.0, -0.45], fairlead: [1.0, -0.1], stiffness: 200, rest_length: 0.3}]
    initial: {z: 0.02, w: -0.1}
    limits: {z: [-0.06, 0.06]}
    added_mass: {heave: 4}
)", "test.yaml");
  ASSERT_EQ(c.bodies.size(), 1u);
  const auto& b = c.bodies[0];
  EXPECT_EQ(b.name, "box");
  EXPECT_EQ(b.motion, BodyMotion::heave);
  ASSERT_TRUE(b.density.has_value());
  EXPECT_FALSE(b.mass || b.inertia || b.centre_of_gravity);
  ASSERT_EQ(b.moorings.size(), 1u);
  EXPECT_TRUE(b.limit_z && !b.limit_x && !b.limit_theta);

  const hywave::sph::RigidBodyConfig m = hywave::rigid_body_config(b, 0, c.rho0);
  EXPECT_EQ(m.motion, hywave::sph::Motion::heave);
  ASSERT_TRUE(m.pto.has_value());
  EXPECT_DOUBLE_EQ(m.pto->damping, 12.5);
  EXPECT_DOUBLE_EQ(m.pto->stiffness, 40.0);
  ASSERT_EQ(m.moorings.size(), 1u);
  EXPECT_DOUBLE_EQ(m.moorings[0].anchor[1], -0.45);
  EXPECT_DOUBLE_EQ(m.moorings[0].fairlead[1], -0.1);
  EXPECT_DOUBLE_EQ(m.moorings[0].stiffness, 200.0);
  EXPECT_DOUBLE_EQ(m.moorings[0].rest_length, 0.3);
  EXPECT_DOUBLE_EQ(m.initial.dz, 0.02);
  EXPECT_DOUBLE_EQ(m.initial.w, -0.1);
  EXPECT_DOUBLE_EQ(m.added_mass.heave, 4.0);
  // mass = rho A = 500 (0.3 x 0.2) = 30 kg/m; I_cg = rho A (a^2 + b^2) / 12; cg the centroid
  const auto mp = hywave::sph::mass_properties(m);
  EXPECT_NEAR(mp.mass, 30.0, 1e-12);
  EXPECT_NEAR(mp.inertia, 500.0 * (0.3 * 0.2) * (0.3 * 0.3 + 0.2 * 0.2) / 12.0, 1e-12);
  EXPECT_NEAR(mp.cg[0], 1.0, 1e-12);
  EXPECT_NEAR(mp.cg[1], 0.0, 1e-12);
}

TEST(BodiesCase, GivenMassInertiaAndCentreOfGravityStand) {
  const Case c = read_case_text(
      one_body("{name: box, polygon: " + kBox + ", mass: 25, inertia: 0.4, centre_of_gravity: [1.0, -0.05], "
               "motion: free, added_mass: auto}"),
      "test.yaml");
  const auto m = hywave::rigid_body_config(c.bodies[0], 0, c.rho0);
  const auto mp = hywave::sph::mass_properties(m);
  EXPECT_DOUBLE_EQ(mp.mass, 25.0);
  EXPECT_DOUBLE_EQ(mp.inertia, 0.4);
  EXPECT_DOUBLE_EQ(mp.cg[1], -0.05);
  const auto est = hywave::sph::added_mass_estimate(c.bodies[0].polygon, c.rho0);
  EXPECT_DOUBLE_EQ(m.added_mass.heave, est.heave);
  EXPECT_GT(m.added_mass.heave, 0.0);
}

TEST(BodiesCase, EveryMotionFormReads) {
  using hywave::sph::Motion;
  const std::vector<std::pair<std::string, Motion>> forms = {
      {"motion: free", Motion::free},
      {"motion: heave", Motion::heave},
      {"motion: {type: surge}", Motion::surge},
      {"motion: pitch, limits: {theta: [-0.2, 0.2]}", Motion::pitch},
      {"motion: {type: hinge, x: 1.0, z: -0.1}, limits: {theta: [-0.3, 0.3]}", Motion::hinge},
      {"motion: {type: prescribed, x: [{amplitude: 0.05, period: 2}], z: [{amplitude: 0.02, period: 1, "
       "phase: 1.5}, {amplitude: 0.01, period: 0.5}], theta: [{amplitude: 0.1, period: 2}]}",
       Motion::prescribed}};
  for (const auto& [keys, motion] : forms) {
    SCOPED_TRACE(keys);
    const Case c = read_case_text(box_with(keys), "test.yaml");
    const auto m = hywave::rigid_body_config(c.bodies[0], 0, c.rho0);
    EXPECT_EQ(m.motion, motion);
    if (motion == Motion::hinge) {
      ASSERT_TRUE(m.hinge.has_value());
      EXPECT_DOUBLE_EQ((*m.hinge)[1], -0.1);
    }
    if (motion == Motion::prescribed) {
      ASSERT_EQ(m.prescribed.z.size(), 2u);
      EXPECT_DOUBLE_EQ(m.prescribed.z[0].phase, 1.5);
      EXPECT_DOUBLE_EQ(m.prescribed.x[0].period, 2.0);
      EXPECT_EQ(m.prescribed.theta.size(), 1u);
    }
  }
}

TEST(BodiesCase, PrescribedTableFileBesideTheCase) {
  TempDir dir;
  dir.write("m.csv", "# a slow surge and heave\nt, x, z, theta\n0, 0, 0, 0\n1.0, 0.05, 0.01, 0.02\n2.0, 0, 0, 0\n");
  const std::string path = dir.write("case.yaml", box_with("motion: {type: prescribed, file: m.csv}"));
  const Case c = read_case(path);
  const auto& b = c.bodies[0];
  EXPECT_EQ(b.motion_file, "m.csv");
  ASSERT_EQ(b.motion_table.size(), 3u);
  const auto m = hywave::rigid_body_config(b, 0, c.rho0);
  ASSERT_EQ(m.prescribed.table.t.size(), 3u);
  EXPECT_DOUBLE_EQ(m.prescribed.table.x[1], 0.05);
  EXPECT_DOUBLE_EQ(m.prescribed.table.theta[1], 0.02);
  // the table's contents belong to the case a checkpoint is resumed by
  dir.write("m.csv", "t, x, z, theta\n0, 0, 0, 0\n1.0, 0.04, 0.01, 0.02\n");
  EXPECT_NE(read_case(path).physics_hash, c.physics_hash);
  // a row out of order is refused, at the file's key, naming its line
  dir.write("m.csv", "0, 0, 0, 0\n1, 0.01, 0, 0\n0.5, 0, 0, 0\n");
  try {
    read_case(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << dump(e.diagnostics());
    EXPECT_EQ(e.diagnostics()[0].key, "bodies[0].motion.file");
    EXPECT_NE(e.diagnostics()[0].message.find("m.csv:3"), std::string::npos) << dump(e.diagnostics());
  }
  // and a file that is not there
  expect_one(box_with("motion: {type: prescribed, file: absent.csv}"), "bodies[0].motion.file",
             "cannot open the motion file");
}

TEST(BodiesCase, MassProperties) {
  expect_one(one_body("{name: box, polygon: " + kBox + ", density: 500, mass: 30, motion: free}"), "bodies[0].mass",
             "density and mass are both given");
  expect_one(one_body("{name: box, polygon: " + kBox + ", motion: free}"), "bodies[0].density",
             "a body needs density");
  expect_one(box_with("motion: free, inertia: -1"), "bodies[0].inertia", "must be > 0");
}

TEST(BodiesCase, PolygonRules) {
  expect_one(one_body("{name: box, polygon: [[0.85, 0.1], [1.15, 0.1], [1.15, -0.1], [0.85, -0.1]], density: 500, "
                      "motion: free}"),
             "bodies[0].polygon", "clockwise");
  expect_one(one_body("{name: L, polygon: [[0.8, -0.1], [1.2, -0.1], [1.2, 0], [1.0, 0], [1.0, 0.1], [0.8, 0.1]], "
                      "density: 500, motion: free}"),
             "bodies[0].polygon", "body 'L' is concave at point 3");
  expect_one(one_body("{name: b, polygon: [[0.9, 0], [1.1, 0]], density: 500, motion: free}"), "bodies[0].polygon",
             "3 to 200 points");
}

TEST(BodiesCase, MotionKeys) {
  expect_one(box_with("motion: hinge"), "bodies[0].motion", "motion: {type: hinge, x: .., z: ..}");
  expect_one(box_with("motion: {type: hinge, x: 1.0}"), "bodies[0].motion.z", "missing required key 'z'");
  expect_one(box_with("motion: {type: heave, theta: [{amplitude: 1, period: 1}]}"), "bodies[0].motion.theta",
             "not a key of a heave motion");
  expect_one(box_with("motion: {type: prescribed}"), "bodies[0].motion.type", "needs its kinematics");
  expect_one(box_with("motion: {type: prescribed, file: m.csv, x: [{amplitude: 0.1, period: 1}]}"),
             "bodies[0].motion.file", "not both");
  expect_one(box_with("motion: {type: prescribed, x: [{amplitude: 0.1, period: 0}]}"),
             "bodies[0].motion.x[0].period", "must be > 0");
  expect_one(box_with("motion: rolling"), "bodies[0].motion", "not a valid body motion");
}

TEST(BodiesCase, DegreesOfFreedomKeys) {
  expect_one(box_with("motion: free, pto: {damping: 10}"), "bodies[0].pto", "one degree of freedom");
  expect_one(box_with("motion: {type: prescribed, z: [{amplitude: 0.01, period: 1}]}, pto: {damping: 10}"),
             "bodies[0].pto", "one degree of freedom");
  expect_one(box_with("motion: heave, pto: {damping: -1}"), "bodies[0].pto.damping", "must be ≥ 0");
  expect_one(box_with("motion: heave, limits: {x: [-0.1, 0.1]}"), "bodies[0].limits.x", "holds x fixed");
  expect_one(box_with("motion: heave, limits: {z: [0.1, -0.1]}"), "bodies[0].limits.z", "min must be <= max");
  expect_one(box_with("motion: heave, initial: {z: 0.1}, limits: {z: [-0.05, 0.05]}"), "bodies[0].limits.z",
             "start displacement");
  expect_one(box_with("motion: heave, initial: {theta: 0.1}"), "bodies[0].initial.theta", "holds theta fixed");
  expect_one(box_with("motion: {type: prescribed, z: [{amplitude: 0.01, period: 1}]}, limits: {z: [-1, 1]}"),
             "bodies[0].limits", "remove limits");
  expect_one(box_with("motion: free, moorings: [{anchor: [1, -0.5], stiffness: 10, rest_length: 0.2}]"),
             "bodies[0].moorings[0].fairlead", "missing required key 'fairlead'");
  expect_one(box_with("motion: free, moorings: [{anchor: [1], fairlead: [1, -0.1], stiffness: 10, rest_length: 0.2}]"),
             "bodies[0].moorings[0].anchor", "expected [x, z]");
}

TEST(BodiesCase, BodiesLieInTheSphWaterClearOfItsEndsAndBed) {
  // outside the SPH domain, within a support of an end wall, below and near the bed
  expect_one(one_body("{name: b, polygon: [[1.9, -0.1], [2.1, -0.1], [2.1, 0.1], [1.9, 0.1]], density: 500, "
                      "motion: free}"),
             "bodies[0].polygon", "outside the SPH domain [0, 2]");
  expect_one(one_body("{name: b, polygon: [[0.02, -0.1], [0.3, -0.1], [0.3, 0.1], [0.02, 0.1]], density: 500, "
                      "motion: free}"),
             "bodies[0].polygon", "of the SPH domain's end");
  expect_one(one_body("{name: b, polygon: [[0.9, -0.6], [1.1, -0.6], [1.1, 0.1], [0.9, 0.1]], density: 500, "
                      "motion: free}"),
             "bodies[0].polygon", "below the bed");
  expect_one(one_body("{name: b, polygon: [[0.9, -0.48], [1.1, -0.48], [1.1, 0.1], [0.9, 0.1]], density: 500, "
                      "motion: free}"),
             "bodies[0].polygon", "of the bed");
  // a clear one, an sph: section missing, a 3D case
  EXPECT_NO_THROW(read_case_text(box_with("motion: free"), "test.yaml"));
  expect_one("name: b\nwater_depth: 0.5\ntank: {x_min: 0, x_max: 2}\ntime: {end: 1}\n"
             "fnpf: {domains: [{x_min: 0, x_max: 2, nx: 41, nz: 6}]}\nbodies: [{name: box, polygon: " +
                 kBox + ", density: 500, motion: free}]\n",
             "bodies", "add an sph: section");
  expect_one(R"(
name: basin3d
water_depth: 0.5
tank: {x_min: 0, x_max: 4}
time: {end: 1, dt: 0.01}
fnpf:
  domains: [{x_min: 0, x_max: 4, nx: 41, nz: 6, y_min: -1, y_max: 1, ny: 21}]
bodies: [{name: box, polygon: [[0.85, -0.1], [1.15, -0.1], [1.15, 0.1], [0.85, 0.1]], density: 500, motion: free}]
)",
             "bodies", "a 3D case (fnpf.domains[].ny) runs the FNPF alone");
}

TEST(BodiesCase, BodiesStayOutOfTheOpenEndsZones) {
  const std::string open = R"(
name: bodies_open
water_depth: 0.5
tank: {x_min: 0, x_max: 2}
time: {end: 1}
sph: {x_min: 0, x_max: 2, dx: 0.01}
coupling: {source: still, regions: [{x_min: 0, x_max: 0.5}]}
)";
  EXPECT_NO_THROW(read_case_text(open + "bodies: [{name: box, polygon: " + kBox + ", density: 500, motion: free}]\n",
                                 "test.yaml"));
  expect_one(open + "bodies: [{name: b, polygon: [[0.4, -0.1], [0.7, -0.1], [0.7, 0.1], [0.4, 0.1]], density: 500, "
                    "motion: free}]\n",
             "bodies[0].polygon", "inside the coupling region [0, 0.5]");
  expect_one(open + "bodies: [{name: b, polygon: [[0.52, -0.1], [0.7, -0.1], [0.7, 0.1], [0.52, 0.1]], density: 500, "
                    "motion: free}]\n",
             "bodies[0].polygon", "of the coupling region [0, 0.5]");
  // the t = 0 pose clear, the surge's limits into the region
  expect_one(open + "bodies: [{name: box, polygon: " + kBox + ", density: 500, motion: surge, limits: {x: [-0.4, 0.1]}}]\n",
             "bodies[0].limits", "over its limits");
}

TEST(BodiesCase, SweptPosesStayInside) {
  // heave limits reaching the bed, a hinge swinging the box's corner into it
  expect_one(box_with("motion: heave, limits: {z: [-0.42, 0.1]}"), "bodies[0].limits", "below the bed (z = -0.5 m there)");
  expect_one(box_with("motion: heave, limits: {z: [-0.37, 0.1]}"), "bodies[0].limits", "within 0.0399 m of the bed");
  EXPECT_NO_THROW(read_case_text(box_with("motion: heave, limits: {z: [-0.3, 0.1]}"), "test.yaml"));
  expect_one(box_with("motion: {type: hinge, x: 1.15, z: -0.45}, limits: {theta: [-1.6, 0.0]}"), "bodies[0].limits",
             "over its limits");
  // prescribed harmonics: their extremes, sum |a|
  EXPECT_NO_THROW(read_case_text(box_with("motion: {type: prescribed, x: [{amplitude: 0.4, period: 2}, "
                                          "{amplitude: 0.4, period: 3}]}"),
                                 "test.yaml"));
  expect_one(box_with("motion: {type: prescribed, x: [{amplitude: 0.5, period: 2}, {amplitude: 0.5, period: 3}]}"),
             "bodies[0].motion", "over its prescribed motion's extremes");
  // free: the start pose (initial) and, with limits, the swept box of poses
  expect_one(box_with("motion: free, initial: {x: 0.9}"), "bodies[0].initial", "at its start pose");
  expect_one(box_with("motion: free, limits: {x: [-0.1, 0.1], z: [-0.3, 0.1], theta: [-3.2, 3.2]}"),
             "bodies[0].limits", "over its limits");
  EXPECT_NO_THROW(read_case_text(box_with("motion: free, limits: {x: [-0.5, 0.5], z: [-0.2, 0.1], theta: [-3.2, 3.2]}"),
                                 "test.yaml"));
}

TEST(BodiesCase, BodiesApartFromStructuresAndEachOther) {
  const std::string wall = "structures: [{name: wall, polygon: [[1.2, -0.3], [1.3, -0.3], [1.3, 0.2], [1.2, 0.2]]}]\n";
  expect_one(kTank + wall + "bodies: [{name: box, polygon: [[1.0, -0.1], [1.25, -0.1], [1.25, 0.1], [1.0, 0.1]], "
                            "density: 500, motion: free}]\n",
             "bodies[0].polygon", "overlaps or touches structure 'wall' (structures[0]) at t = 0");
  expect_one(kTank + wall + "bodies: [{name: box, polygon: " + kBox + ", density: 500, motion: surge, "
                            "limits: {x: [-0.1, 0.1]}}]\n",
             "bodies[0].limits", "structure 'wall'");
  EXPECT_NO_THROW(read_case_text(kTank + wall + "bodies: [{name: box, polygon: " + kBox +
                                     ", density: 500, motion: surge, limits: {x: [-0.1, 0.0]}}]\n",
                                 "test.yaml"));
  const std::string two = kTank + "bodies:\n  - {name: a, polygon: " + kBox + ", density: 500, motion: heave}\n";
  expect_one(two + "  - {name: b, polygon: [[1.1, -0.1], [1.4, -0.1], [1.4, 0.1], [1.1, 0.1]], density: 500, "
                   "motion: heave}\n",
             "bodies[1].polygon", "body 'a' (bodies[0]");
  expect_one(two + "  - {name: b, polygon: [[1.2, -0.1], [1.4, -0.1], [1.4, 0.1], [1.2, 0.1]], density: 500, "
                   "motion: surge, limits: {x: [-0.2, 0.2]}}\n",
             "bodies[1].limits", "body 'a' (bodies[0]");
  expect_one(two + "  - {name: a, polygon: [[1.5, -0.1], [1.7, -0.1], [1.7, 0.1], [1.5, 0.1]], density: 500, "
                   "motion: heave}\n",
             "bodies[1].name", "duplicate body name 'a'");
}

TEST(BodiesCase, InvalidExampleFile) {
  const std::string file = std::string(HYWAVE_SOURCE_DIR) + "/cases/invalid/body_overlaps_structure.yaml";
  try {
    read_case(file);
    ADD_FAILURE() << file << " was accepted";
  } catch (const InputError& e) {
    const auto& ds = e.diagnostics();
    ASSERT_EQ(ds.size(), 1u) << dump(ds);
    EXPECT_EQ(ds[0].key, "bodies[0].polygon");
    EXPECT_EQ(ds[0].file, file);
    EXPECT_EQ(ds[0].line, 13);
    EXPECT_GT(ds[0].column, 0);
    EXPECT_NE(ds[0].message.find("overlaps or touches structure 'pile'"), std::string::npos) << dump(ds);
  }
}

TEST(BodiesCase, CheckPassesAndRunStopsBeforeItStarts) {
  TempDir dir;
  const std::string path = dir.write("case.yaml", box_with("motion: heave, pto: {damping: 10}"));
  const auto check = hywave_test::run("check " + path);
  EXPECT_EQ(check.code, 0) << check.output;
  EXPECT_NE(check.output.find("valid case 'bodies'"), std::string::npos) << check.output;
  const std::string out = (dir.path / "out").string();
  const auto run = hywave_test::run("run " + path + " --quiet --out " + out);
  EXPECT_EQ(run.code, 2) << run.output;
  EXPECT_NE(run.output.find("'bodies'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("read and checked (hywave check) but not yet simulated"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out)) << "a refused run wrote " << out;
  // check refuses what the reader refuses, as run does
  const std::string bad = dir.write("bad.yaml", box_with("motion: free, pto: {damping: 10}"));
  const auto refused = hywave_test::run("check " + bad);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("bodies[0].pto"), std::string::npos) << refused.output;
}

TEST(BodiesCase, DocumentedExampleChecks) {  // docs/case-format.md, "bodies"
  const Case c = read_case_text(kTank + R"(
bodies:
  - name: buoy
    polygon: [[0.85, -0.1], [1.15, -0.1], [1.15, 0.1], [0.85, 0.1]]
    density: 500                # mass 30 kg/m, inertia 0.325 kg m^2/m about the centroid
    motion: heave
    pto: {damping: 20, stiffness: 0}
    moorings: [{anchor: [1.0, -0.5], fairlead: [1.0, -0.1], stiffness: 200, rest_length: 0.35}]
    initial: {z: 0.02}          # a heave decay from 2 cm up
    limits: {z: [-0.1, 0.1]}
  - name: flap
    polygon: [[1.50, -0.45], [1.56, -0.45], [1.56, 0.05], [1.50, 0.05]]
    mass: 12
    motion: {type: hinge, x: 1.53, z: -0.45}
    limits: {theta: [-0.3, 0.3]}
)", "test.yaml");
  const auto m = hywave::rigid_body_configs(c);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(hywave::sph::mass_properties(m[0]).inertia, 0.325, 1e-12);
  EXPECT_EQ(m[1].motion, hywave::sph::Motion::hinge);
}

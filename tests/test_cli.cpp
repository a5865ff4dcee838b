// The hywave command end to end: exit codes (0, 2, 3), located messages, outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

using hywave_test::read_text;
using hywave_test::Result;
using hywave_test::run;
using hywave_test::src;

TEST(Cli, EveryInvalidCaseExitsTwoWithALocatedMessage) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(src("cases/invalid"))) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    for (const char* verb : {"check", "run --quiet --out /tmp/hywave_cli_invalid"}) {
      const Result r = run(std::string(verb) + " " + e.path().string());
      EXPECT_EQ(r.code, 2) << e.path() << "\n" << r.output;
      // file:line:column: error: 'key': ...
      EXPECT_NE(r.output.find(e.path().filename().string() + ":"), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("error: '"), std::string::npos) << r.output;
    }
  }
  EXPECT_GE(n, 10);
}

TEST(Cli, EveryShippedCaseChecksClean) {
  // the cases we ship (paper, verification, the demo) must pass their own checks: a key
  // renamed or a new check must not leave one of them behind
  int n = 0;
  for (const char* dir : {"cases/paper", "cases/verification"})
    for (const auto& e : std::filesystem::directory_iterator(src(dir))) {
      if (e.path().extension() != ".yaml") continue;
      ++n;
      const Result r = run("check " + e.path().string());
      EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.output;
    }
  EXPECT_GE(n, 30);
}

TEST(Cli, CheckPrintsDerivedQuantities) {
  const Result r = run("check " + src("cases/paper/regular_case10_fnpf.yaml"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* s : {"wave length", "kh", "points per wavelength", "dt", "steps", "estimated run time"})
    EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
}

TEST(Cli, CheckOfACoupledCaseGivesTheReturnCurrentItExpects) {
  // the demo: H = 0.1 m, T = 2 s, d = 0.66 m, c = L/T = 2.262 m/s: g H^2 / (8 c d) = 8.21 mm/s;
  // switched off, no such line
  Result r = run("check " + src("cases/demo.yaml"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("return current     U_r ~ 0.00821 m/s"), std::string::npos) << r.output;
  r = run("check " + src("cases/demo.yaml") + " --set coupling.return_current=false");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("return current"), std::string::npos) << r.output;
}

TEST(Cli, BadSetOverrideExitsTwo) {
  const Result r = run("check " + src("cases/demo.yaml") + " --set fnpf.domains.4.nx=3");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set"), std::string::npos) << r.output;
}

TEST(Cli, ShortRunWritesTheContractOutputs) {
  // the demo is a coupled flume: both models' fields, the gauges and the timers per model
  const std::string out = "/tmp/hywave_cli_demo";
  std::filesystem::remove_all(out);
  const Result r = run("run --quiet " + src("cases/demo.yaml") + " --out " + out +
                       " --set time.end=0.2 --set output.fields_every=0.1");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"gauges.csv", "theory.csv", "summary.json", "log.txt", "fields/fnpf.pvd",
                        "fields/fnpf_000000.vtu", "fields/sph.pvd", "fields/sph_000000.vtu"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  std::ifstream g(out + "/gauges.csv");
  std::string header;
  std::getline(g, header);
  EXPECT_EQ(header, "t,g6,g9,g12,g14");
  int rows = 0;
  for (std::string line; std::getline(g, line);) ++rows;
  EXPECT_EQ(rows, 11);  // t = 0 ... 0.2 every 0.02 s
  const std::string summary = read_text(out + "/summary.json");
  for (const char* key : {"\"sph\":", "\"fnpf\":", "\"coupling\":", "\"output\":", "\"mass_by_model\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
}

TEST(Cli, RunsWithThePassiveWaitPolicyUnlessTheUserSetsOne) {
  // libgomp's spinning threads slow a run that shares the machine (docs/performance.md)
  const std::string out = "/tmp/hywave_cli_wait";
  const std::string args = "run --quiet " + src("cases/verification/sph_dam_break.yaml") +
                           " --out " + out + " --set time.end=0.01 --set output.fields_every=0";
  for (const auto& [env, expected] :
       {std::pair<std::string, std::string>{"env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT ", "passive"},
        {"env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active ", "active"},
        {"env -u OMP_WAIT_POLICY GOMP_SPINCOUNT=1000 ", "GOMP_SPINCOUNT=1000"}}) {
    std::filesystem::remove_all(out);
    const std::string cmd = env + std::string(HYWAVE_EXE) + " " + args + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    const std::string summary = read_text(out + "/summary.json");
    EXPECT_NE(summary.find("\"omp_wait_policy\": \"" + expected + "\""), std::string::npos)
        << env << summary.substr(0, 400);
  }
}

TEST(Cli, UnstableRunExitsThreeAndKeepsOutputs) {
  // a time step far beyond the RK4 stability limit of the surface equations
  const std::string out = "/tmp/hywave_cli_unstable";
  std::filesystem::remove_all(out);
  const Result r = run("run --quiet " + src("cases/demo.yaml") + " --out " + out +
                       " --set time.dt=0.5 --set time.end=200 --set fnpf.domains.0.nx=601");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("unstable at t ="), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/gauges.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/fields/fnpf.pvd"));
}

TEST(Cli, SettlingRunsBeforeTheStartAndIsReported) {
  // sph.settle_time: the SPH settles before t = 0; the gauges still start at t = 0, the
  // ledger starts after the settling, and log.txt and summary.json report it
  const std::string out = "/tmp/hywave_cli_settle";
  std::filesystem::remove_all(out);
  const Result r = run("run --quiet " + src("cases/demo.yaml") + " --out " + out +
                       " --set sph.settle_time=0.05 --set time.end=0.04 --set output.fields_every=0");
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream g(out + "/gauges.csv");
  std::string header, first;
  std::getline(g, header);
  std::getline(g, first);
  EXPECT_EQ(first.substr(0, first.find(',')), "0.000000");
  const std::string log = read_text(out + "/log.txt");
  EXPECT_NE(log.find("settled the SPH over 0.05 s"), std::string::npos) << log;
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"settle\":"), std::string::npos);
}

TEST(Cli, UnusableOutputDirectoryOrThreadCountExitsTwoBeforeRunning) {
  const std::string file = "/tmp/hywave_cli_out_is_a_file";
  std::ofstream(file) << "x";
  Result r = run("run --quiet " + src("cases/demo.yaml") + " --out " + file);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("it is a file"), std::string::npos) << r.output;
  r = run("run --quiet " + src("cases/demo.yaml") + " --out /tmp/hywave_cli_threads --threads -1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
}

TEST(Cli, CaseBeyondTheLimitsIsRefusedUnlessForced) {
  // the demo needs about 36 MB and 6500 particles: a limit below each refuses it
  for (const char* lim : {"--max-memory 0.01", "--max-particles 1000", "--max-nodes 100", "--max-steps 10"}) {
    Result r = run("check " + src("cases/demo.yaml") + " " + lim);
    EXPECT_EQ(r.code, 2) << lim << "\n" << r.output;
    EXPECT_NE(r.output.find(std::string(lim).substr(0, std::string(lim).find(' '))), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
    r = run("check " + src("cases/demo.yaml") + " " + lim + " --force");
    EXPECT_EQ(r.code, 0) << lim << "\n" << r.output;
  }
  const Result r = run("run --quiet " + src("cases/demo.yaml") + " --out /tmp/hywave_cli_limits --max-steps 10");
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(Cli, CheckWarnsOutsideTheCouplingGuidesMeasuredRange) {
  // coupled_wave_short: a region of 0.77 L, beta 3.5, kh 1.30, H/L 0.021, H/dx 1.6: inside
  // every range docs/coupling_guide.md measured; a region of 0.15 L is not
  const std::string c = src("cases/verification/coupled_wave_short.yaml");
  Result r = run("check " + c);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  r = run("check " + c + " --set 'coupling.regions=[{x_min: 3.0, x_max: 3.3}]'");
  ASSERT_EQ(r.code, 0) << r.output;  // a warning, not a refusal
  EXPECT_NE(r.output.find("warning: 'coupling.regions[0]': the region's length is 0.155 L"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("coupling_guide.md recommends"), std::string::npos) << r.output;
  r = run("check " + c + " --set coupling.beta=8");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: 'coupling.beta'"), std::string::npos) << r.output;
}

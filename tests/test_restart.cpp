// Checkpoint and restart end to end (app/checkpoint.hpp): a run stopped by SIGTERM at a
// random step and resumed writes the same bytes as the run that was never stopped; a
// raised time.end goes on from the end; a corrupted, truncated or foreign checkpoint is
// refused with exit 2. ctest gives each test one OpenMP thread.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;

using hywave_test::Result;
using hywave_test::run;
using hywave_test::spawn;
using hywave_test::src;
std::string read_bytes(const std::string& path) { return hywave_test::read_text(path); }

std::size_t lines(const std::string& path) {
  const std::string s = read_bytes(path);
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

void expect_same_csvs(const std::string& a, const std::string& b, const std::vector<std::string>& names) {
  for (const auto& n : names) {
    ASSERT_TRUE(fs::exists(a + "/" + n)) << a << "/" << n;
    EXPECT_EQ(read_bytes(a + "/" + n), read_bytes(b + "/" + n)) << n << " differs between " << a << " and " << b;
  }
}

const std::string kDemo = "cases/demo.yaml";
// 2 s of the coupled demo: FNPF generation, the coupling region into the SPH, multi-rate
const std::string kDemoArgs = " --quiet --set time.end=2 --set output.fields_every=0.5";

}  // namespace

TEST(Restart, CoupledRunStoppedBySigtermAtARandomStepResumesByteForByte) {
  const std::string full = "/tmp/hywave_restart_full", part = "/tmp/hywave_restart_part";
  fs::remove_all(full);
  fs::remove_all(part);
  ASSERT_EQ(run("run " + src(kDemo) + " --out " + full + kDemoArgs).code, 0);
  const std::size_t rows = lines(full + "/gauges.csv");  // header + 101 samples
  ASSERT_GT(rows, 50u);
  // stop once the gauges hold a random number of rows (the CSVs flush every 0.01 s of wall
  // time here): the step it stops at is random, and it is not the end
  std::random_device rd;
  const std::size_t stop_rows = std::uniform_int_distribution<std::size_t>(5, rows - 20)(rd);
  const pid_t pid = spawn("run " + src(kDemo) + " --out " + part + kDemoArgs + " --set output.progress_every=0.01");
  ASSERT_GE(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(part + "/gauges.csv") < stop_rows &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 143) << "stopped at gauge row " << stop_rows << " of " << rows;
  const std::string stopped = read_bytes(part + "/summary.json");
  EXPECT_NE(stopped.find("\"status\": \"stopped\""), std::string::npos) << stopped.substr(0, 300);
  EXPECT_NE(stopped.find("\"stopped_by\": \"SIGTERM\""), std::string::npos);
  EXPECT_LT(lines(part + "/gauges.csv"), rows) << "the run ended before the signal";
  // every row whole: the stopped outputs are a prefix of the full run's
  const std::string g_full = read_bytes(full + "/gauges.csv"), g_part = read_bytes(part + "/gauges.csv");
  EXPECT_EQ(g_full.compare(0, g_part.size(), g_part), 0);

  const Result r = run("run " + src(kDemo) + " --out " + part + kDemoArgs + " --resume");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_same_csvs(full, part, {"gauges.csv", "theory.csv", "energy.csv", "open_boundary.csv", "sph_ledger.csv"});
  EXPECT_EQ(read_bytes(full + "/fields/sph.pvd"), read_bytes(part + "/fields/sph.pvd"));
  const std::string summary = read_bytes(part + "/summary.json");
  EXPECT_NE(summary.find("\"resumes\": 1"), std::string::npos);
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos);
}

TEST(Restart, RaisedEndTimeGoesOnFromTheEndAsOneRun) {
  // SPH only, both schemes; probes (the SPH's pressure at the wall) included
  for (const char* scheme : {"dual", "paper"}) {
    const std::string one = "/tmp/hywave_restart_one", two = "/tmp/hywave_restart_two";
    fs::remove_all(one);
    fs::remove_all(two);
    const std::string base = "run " + src("cases/verification/sph_dam_break.yaml") +
                             " --quiet --set sph.dx=0.05 --set output.fields_every=0.1 "
                             "--set sph.scheme=" + std::string(scheme);
    ASSERT_EQ(run(base + " --out " + one + " --set time.end=0.3").code, 0);
    ASSERT_EQ(run(base + " --out " + two + " --set time.end=0.17").code, 0);
    const Result r = run(base + " --out " + two + " --set time.end=0.3 --resume");
    ASSERT_EQ(r.code, 0) << r.output;
    expect_same_csvs(one, two, {"gauges.csv", "probes.csv", "energy.csv"});
  }
}

TEST(Restart, CheckpointsDoNotChangeTheRun) {
  const std::string plain = "/tmp/hywave_restart_plain", often = "/tmp/hywave_restart_often";
  fs::remove_all(plain);
  fs::remove_all(often);
  const std::string base = "run " + src("cases/verification/sph_dam_break.yaml") +
                           " --quiet --set sph.dx=0.05 --set time.end=0.3";
  ASSERT_EQ(run(base + " --out " + plain).code, 0);
  ASSERT_EQ(run(base + " --out " + often + " --set output.checkpoint_every=0.013").code, 0);
  expect_same_csvs(plain, often, {"gauges.csv", "probes.csv", "energy.csv"});
  const std::string log = read_bytes(often + "/log.txt");
  std::size_t n = 0;
  for (std::size_t at = log.find("checkpoint at"); at != std::string::npos; at = log.find("checkpoint at", at + 1)) ++n;
  EXPECT_GE(n, 20u) << log;  // every 0.013 s over 0.3 s, and the end
}

TEST(Restart, FnpfOnlyRunResumesByteForByte) {
  // outputs must not change the run: the end of the first part writes fields (a GMRES
  // solve of the present state) where the uninterrupted run does not
  const std::string one = "/tmp/hywave_restart_f1", two = "/tmp/hywave_restart_f2";
  fs::remove_all(one);
  fs::remove_all(two);
  const std::string base = "run " + src("cases/paper/regular_case10_fnpf.yaml") +
                           " --quiet --set output.fields_every=0.3";
  ASSERT_EQ(run(base + " --out " + one + " --set time.end=0.8").code, 0);
  ASSERT_EQ(run(base + " --out " + two + " --set time.end=0.45").code, 0);
  ASSERT_EQ(run(base + " --out " + two + " --set time.end=0.8 --resume").code, 0);
  expect_same_csvs(one, two, {"gauges.csv", "theory.csv"});
}

TEST(Restart, RefusesAMissingCorruptedTruncatedOrForeignCheckpoint) {
  const std::string dir = "/tmp/hywave_restart_bad";
  fs::remove_all(dir);
  const std::string base = "run " + src("cases/verification/sph_dam_break.yaml") +
                           " --quiet --set sph.dx=0.05 --set time.end=0.05 --out " + dir;
  {
    const Result r = run(base + " --resume");  // nothing to resume
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("no checkpoint"), std::string::npos) << r.output;
  }
  ASSERT_EQ(run(base).code, 0);
  const std::string file = dir + "/checkpoint/state.bin";
  const std::string good = read_bytes(file);
  ASSERT_GT(good.size(), 1000u);
  auto write = [&](const std::string& bytes) { std::ofstream(file, std::ios::binary) << bytes; };
  {
    std::string bad = good;
    bad[bad.size() / 2] ^= 0x5a;
    write(bad);
    const Result r = run(base + " --resume");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("corrupted"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("state.bin"), std::string::npos) << r.output;
  }
  {
    write(good.substr(0, good.size() - 100));
    const Result r = run(base + " --resume");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("truncated"), std::string::npos) << r.output;
  }
  {
    write(good);
    const Result r = run(base + " --resume --set sph.alpha=0.02");  // another physics
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("another case"), std::string::npos) << r.output;
  }
  {
    // the outputs lost: resuming would leave a gap
    fs::remove(dir + "/gauges.csv");
    const Result r = run(base + " --resume --set time.end=0.1");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find("gauges.csv"), std::string::npos) << r.output;
  }
}

TEST(Restart, SigintStopsTheRunWithExit130) {
  const std::string dir = "/tmp/hywave_restart_twice";
  fs::remove_all(dir);
  const pid_t pid = spawn("run " + src(kDemo) + " --out " + dir + " --quiet --set time.end=20");
  ASSERT_GE(pid, 0);
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(dir + "/gauges.csv") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_TRUE(fs::exists(dir + "/checkpoint/state.bin"));
  EXPECT_NE(read_bytes(dir + "/summary.json").find("\"stopped_by\": \"SIGINT\""), std::string::npos);
}

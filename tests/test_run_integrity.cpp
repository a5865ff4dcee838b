// Runs that cannot lie (docs/validation/hostile_input.md): exit 0 and "completed" only when
// every output, the final checkpoint and summary.json were written; a full disk exits 4 and
// resumes byte for byte; one --out per run; stops at every phase, repeated deliveries
// included; a case file that is not one. The chamber case at one thread.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using hywave_test::read_text;
using hywave_test::Result;
using hywave_test::run;
using hywave_test::spawn;
using hywave_test::src;

const std::string kCase = src("cases/verification/sph_chamber_constant.yaml");
// 0.4 s of the chamber, a checkpoint every 0.1 s
const std::string kArgs = " --quiet --threads 1 --set time.end=0.4 --set output.fields_every=0.2"
                          " --set output.checkpoint_every=0.1";
const std::vector<std::string> kCsvs = {"gauges.csv", "energy.csv", "structures.csv", "chamber.csv"};

std::string status_of(const std::string& dir) {
  const std::string s = read_text(dir + "/summary.json");
  const auto at = s.find("\"status\": \"");
  return at == std::string::npos ? "" : s.substr(at + 11, s.find('"', at + 11) - at - 11);
}

// the uninterrupted run, once per test process (ctest runs the tests at once, each in its
// own process: each its own folder)
const std::string& reference() {
  static const std::string dir = [] {
    const std::string d = std::string("/tmp/hywave_integrity_ref_") +
                          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(d);
    const Result r = run("run " + kCase + " --out " + d + kArgs);
    EXPECT_EQ(r.code, 0) << r.output;
    return d;
  }();
  return dir;
}

void expect_same_as_reference(const std::string& dir) {
  for (const auto& n : kCsvs) EXPECT_EQ(read_text(dir + "/" + n), read_text(reference() + "/" + n)) << n;
}

int wait_exit(pid_t pid) {
  int st = 0;
  waitpid(pid, &st, 0);
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// waits until DIR's gauges hold `rows` lines (the run is under way), at most 60 s
bool wait_rows(const std::string& dir, std::size_t rows) {
  for (int i = 0; i < 6000; ++i) {
    const std::string g = read_text(dir + "/gauges.csv");
    if (static_cast<std::size_t>(std::count(g.begin(), g.end(), '\n')) >= rows) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

std::string with_fault(const std::string& after, const std::string& path) {
  return "env HYWAVE_FAULT_AFTER=" + after + " HYWAVE_FAULT_PATH=" + path + " LD_PRELOAD=" + HYWAVE_WRITE_FAULT + " ";
}

Result run_env(const std::string& env, const std::string& args) {
  return hywave_test::run_with(env, args);
}

}  // namespace

TEST(RunIntegrity, FullDiskExitsFourNeverCompletedAndResumesByteForByte) {
  reference();
  const std::string out = "/tmp/hywave_integrity_full";
  fs::remove_all(out);
  // gauges.csv finds the disk full after 600 bytes (about 0.3 s of rows): the checkpoint at
  // 0.2 s is the last good one, and the resume goes on from it
  const Result r = run_env(with_fault("600", "gauges.csv"), "run " + kCase + " --out " + out + kArgs);
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("gauges.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  EXPECT_EQ(status_of(out), "output_error");
  const Result again = run("run " + kCase + " --out " + out + kArgs + " --resume");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(status_of(out), "completed");
  expect_same_as_reference(out);
}

TEST(RunIntegrity, FinalCheckpointOrSummaryThatCannotBeWrittenIsNotCompleted) {
  const std::string out = "/tmp/hywave_integrity_final";
  for (const char* part : {"checkpoint/state", "summary.json"}) {
    fs::remove_all(out);
    // the first checkpoint (or summary) at 0.1 s is written, the next ones find the disk full
    const std::string after = std::string(part) == "summary.json" ? "100" : "1";
    const Result r = run_env(with_fault(after, part), "run " + kCase + " --out " + out + kArgs);
    EXPECT_EQ(r.code, 4) << part << "\n" << r.output;
    EXPECT_NE(r.output.find(part), std::string::npos) << r.output;
    EXPECT_NE(status_of(out), "completed") << part;
  }
}

TEST(RunIntegrity, AFieldThatCannotBeWrittenLeavesNoPartOfItAndNoFalseHint) {
  const std::string out = "/tmp/hywave_integrity_field";
  fs::remove_all(out);
  const Result r = run_env(with_fault("1000", "sph_000001"),
                           "run " + kCase + " --out " + out + " --quiet --threads 1 --set time.end=0.4 "
                           "--set output.fields_every=0.2");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("sph_000001.vtu"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no checkpoint was written"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/fields/sph_000001.vtu"));
  EXPECT_FALSE(fs::exists(out + "/fields/sph_000001.vtu.tmp"));
  EXPECT_EQ(status_of(out), "output_error");
}

TEST(RunIntegrity, SecondRunIntoOneFolderIsRefusedAndARepeatedStopStillCheckpoints) {
  reference();
  const std::string out = "/tmp/hywave_integrity_lock";
  fs::remove_all(out);
  const pid_t first = spawn("run " + kCase + " --out " + out + kArgs);
  ASSERT_TRUE(wait_rows(out, 4));
  const Result second = run("run " + kCase + " --out " + out + kArgs + " --force");
  EXPECT_EQ(second.code, 2) << second.output;
  EXPECT_NE(second.output.find("in use by another hywave run (PID " + std::to_string(first) + ")"), std::string::npos)
      << second.output;
  // one stop delivered twice (as `timeout` does, to the process and to its group)
  kill(first, SIGTERM);
  kill(first, SIGTERM);
  EXPECT_EQ(wait_exit(first), 143);
  EXPECT_EQ(status_of(out), "stopped");
  ASSERT_TRUE(fs::exists(out + "/checkpoint/state.bin"));
  const Result resumed = run("run " + kCase + " --out " + out + kArgs + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  expect_same_as_reference(out);
}

TEST(RunIntegrity, FreshRunIntoAnEarlierRunsFolderIsRefusedUnlessForcedWhichClearsIt) {
  const std::string out = "/tmp/hywave_integrity_fresh";
  fs::remove_all(out);
  ASSERT_EQ(run("run " + kCase + " --out " + out + " --quiet --threads 1 --set time.end=0.02").code, 0);
  const std::string dam = src("cases/verification/sph_dam_break.yaml") + " --out " + out +
                          " --quiet --threads 1 --set time.end=0.01 --set output.fields_every=0";
  Result r = run("run " + dam);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("case 'sph_chamber_constant', status 'completed'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(out + "/chamber.csv"));
  r = run("run " + dam + " --force");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out + "/chamber.csv"));  // the other case's output is gone
  EXPECT_NE(read_text(out + "/summary.json").find("\"case\": \"sph_dam_break\""), std::string::npos);
}

TEST(RunIntegrity, ResumeWithATimeEndBeforeTheCheckpointIsRefused) {
  const std::string out = "/tmp/hywave_integrity_end";
  fs::remove_all(out);
  const std::string a = "run " + kCase + " --out " + out + " --quiet --threads 1";
  ASSERT_EQ(run(a + " --set time.end=0.04").code, 0);
  Result r = run(a + " --set time.end=0.02 --resume");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("'time.end': 0.02 s is before the checkpoint's time, t = 0.04 s"), std::string::npos)
      << r.output;
  const std::string summary = read_text(out + "/summary.json");
  r = run(a + " --set time.end=0.04 --resume");  // at the end already: nothing to run, nothing touched
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("nothing to run"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(out + "/summary.json"), summary);
}

TEST(RunIntegrity, StopWhileSettlingEndsPromptlyWithoutACheckpoint) {
  const std::string out = "/tmp/hywave_integrity_settle";
  fs::remove_all(out);
  const pid_t pid = spawn("run " + kCase + " --out " + out + " --threads 1 --set sph.settle_time=100");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto t0 = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid), 143);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_EQ(status_of(out), "stopped");
  EXPECT_NE(read_text(out + "/summary.json").find("stopped while settling"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/checkpoint/state.bin"));
}

TEST(RunIntegrity, ACaseFileThatIsNotOneIsRefusedAtOnce) {
  mkfifo("/tmp/hywave_integrity_fifo", 0644);
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& [path, why] : std::vector<std::pair<std::string, std::string>>{
           {"/dev/zero", "not a regular file"},
           {"/tmp/hywave_integrity_fifo", "not a regular file"},
           {"/tmp", "is a directory"}}) {
    const Result r = run("check " + path);
    EXPECT_EQ(r.code, 2) << path << "\n" << r.output;
    EXPECT_NE(r.output.find(why), std::string::npos) << r.output;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  const std::string big = "/tmp/hywave_integrity_big.yaml";
  fs::resize_file((std::ofstream(big) << "name: big\n", big), 5u << 20);
  Result r = run("check " + big);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("over the limit"), std::string::npos) << r.output;
  std::ofstream(big) << "name: a\n---\nname: b\n";
  r = run("check " + big);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(":3:1: error: a second YAML document"), std::string::npos) << r.output;
}

TEST(RunIntegrity, ThreadCountsBeyondTheMachineAreRefused) {
  for (const char* n : {"-1", "100000", "20000"}) {
    const Result r = run("run " + kCase + " --out /tmp/hywave_integrity_threads --threads " + n);
    EXPECT_EQ(r.code, 2) << n << "\n" << r.output;
    EXPECT_NE(r.output.find("give 0 (all cores) to"), std::string::npos) << r.output;
  }
}

TEST(RunIntegrity, TheFailedStatesFieldsCarryTheTimeItFailedAt) {
  // the dam break at a fixed dt far beyond its stability: unstable at the second step
  const std::string out = "/tmp/hywave_integrity_unstable";
  fs::remove_all(out);
  const Result r = run("run " + src("cases/verification/sph_dam_break.yaml") + " --out " + out +
                       " --quiet --threads 1 --set time.dt=0.01 --set output.fields_every=0.05 --set time.end=2");
  ASSERT_EQ(r.code, 3) << r.output;
  const auto at = r.output.find("unstable at t = ");
  ASSERT_NE(at, std::string::npos) << r.output;
  const double t_failed = std::stod(r.output.substr(at + 16));
  const std::string pvd = read_text(out + "/fields/sph.pvd");
  const auto last = pvd.rfind("timestep=\"");
  ASSERT_NE(last, std::string::npos) << pvd;
  EXPECT_NEAR(std::stod(pvd.substr(last + 10)), t_failed, 1e-9) << pvd;
  EXPECT_GT(t_failed, 0.0);
  EXPECT_EQ(status_of(out), "unstable");
}

#include "app/run_folder.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.hpp"

namespace hywave {

namespace fs = std::filesystem;

const std::vector<std::string>& run_output_names() {
  static const std::vector<std::string> names = {
      "summary.json",    "log.txt",         "gauges.csv",      "theory.csv",    "probes.csv",
      "energy.csv",      "sph_budget.csv",  "structures.csv",  "chamber.csv",   "sph_ledger.csv",
      "open_boundary.csv", "decomposition.csv", "fields",      "checkpoint"};
  return names;
}

namespace {

[[noreturn]] void refuse(const std::string& message) {
  throw InputError(std::vector<Diagnostic>{{"--out", 0, 0, "", message}});
}

void probe_writable(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!ec && fs::is_directory(dir)) {
    const std::string probe = dir + "/.hywave_write_test." + std::to_string(::getpid());
    std::ofstream f(probe);
    if (f << "ok" && f.flush()) {
      f.close();
      fs::remove(probe, ec);
      return;
    }
  }
  refuse(fmt::format("cannot write the output directory '{}'{}: give --out a writable directory", dir,
                     fs::exists(dir) && !fs::is_directory(dir) ? " (it is a file)" : ""));
}

// "case 'x', status 'y'" from an earlier run's summary.json, or "" when it has none
std::string earlier_run(const std::string& dir) {
  std::ifstream f(dir + "/summary.json");
  if (!f) return "";
  try {
    const nlohmann::json j = nlohmann::json::parse(f);
    std::string s = fmt::format("case '{}', status '{}'", j.value("case", "?"), j.value("status", "?"));
    if (j.value("status", "") == "running" && j.contains("pid"))
      s += fmt::format(" (by PID {}, which ended without a summary)", j["pid"].get<long>());
    return s;
  } catch (const std::exception&) {
    return "an unreadable summary.json";
  }
}

}  // namespace

std::vector<std::string> RunFolder::earlier_outputs(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code ec;
  for (const auto& n : run_output_names())
    if (fs::exists(dir + "/" + n, ec)) found.push_back(n);
  return found;
}

RunFolder::RunFolder(const std::string& dir, const Communicator& comm, bool resume, bool force) {
  std::optional<std::string> refusal;
  if (comm.root()) {
    try {
      probe_writable(dir);
      const std::string lock = dir + "/.hywave.lock";
      fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) refuse(fmt::format("cannot open {}: {}", lock, os_reason(errno)));
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        std::string pid;
        std::ifstream(lock) >> pid;
        ::close(fd_);
        fd_ = -1;
        refuse(fmt::format("'{}' is in use by another hywave run (PID {}): wait for it to end, stop it "
                           "(kill -TERM {}), or give another --out",
                           dir, pid.empty() ? "unknown" : pid, pid.empty() ? "PID" : pid));
      }
      const std::string me = std::to_string(::getpid()) + "\n";
      if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
        refuse(fmt::format("cannot write {}: {}", lock, os_reason(errno)));
      const std::vector<std::string> earlier = earlier_outputs(dir);
      if (!resume && !earlier.empty()) {
        if (!force) {
          std::string list;
          for (const auto& n : earlier) list += (list.empty() ? "" : ", ") + n;
          const std::string who = earlier_run(dir);
          refuse(fmt::format("'{}' holds the outputs of an earlier run{} ({}): go on with it with --resume, "
                             "replace them with --force, or give another --out",
                             dir, who.empty() ? "" : " (" + who + ")", list));
        }
        std::error_code ec;
        for (const auto& n : earlier) fs::remove_all(dir + "/" + n, ec);
        if (ec) refuse(fmt::format("--force: cannot clear the earlier outputs in '{}': {}", dir, ec.message()));
      }
    } catch (const InputError& e) {
      refusal = e.diagnostics().front().message;
    }
  }
  if (comm.size() > 1 && comm.max(refusal ? 1.0 : 0.0) > 0 && !refusal)
    refusal = "rank 0 refused the output directory";
  if (refusal) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    refuse(*refusal);
  }
}

RunFolder::~RunFolder() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace hywave

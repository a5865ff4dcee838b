// The hywave command: `hywave run CASE [--out DIR] [--set k.p=v]... [--threads N] [--resume]
// [--force]` and `hywave check CASE`. Exit codes: 0 ok, 1 internal error, 2 invalid input (a
// refused checkpoint or output folder included), 3 the run went unstable, 4 an output could
// not be written (a full disk, a read-only folder), 128 + the signal when stopped by SIGTERM
// (143) or SIGINT (130): after writing a checkpoint when the run had started.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/bodies_config.hpp"
#include "app/coupling_advice.hpp"
#include "app/run_folder.hpp"
#include "app/simulation.hpp"
#include "app/stop_signal.hpp"
#include "core/communicator.hpp"
#include "core/error.hpp"
#include "core/mpi_environment.hpp"
#include "io/case.hpp"

namespace {

std::vector<hywave::io::Override> parse_overrides(const std::vector<std::string>& sets) {
  std::vector<hywave::io::Override> o;
  std::vector<hywave::Diagnostic> bad;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      bad.push_back({"--set", 0, 0, s, "expected key.path=value, e.g. --set fnpf.domains.0.nx=900"});
    else
      o.push_back({s.substr(0, eq), s.substr(eq + 1)});
  }
  if (!bad.empty()) throw hywave::InputError(bad);
  return o;
}

}  // namespace

// OpenMP's wait policy. libgomp reads OMP_WAIT_POLICY and GOMP_SPINCOUNT once, when it is
// loaded, and by default its idle threads spin, which slows a run that shares the machine
// with other work several times over (docs/performance.md). Unless the user set either
// variable, hywave sets the passive policy and starts itself again, so that it takes effect.
static void use_passive_wait_policy(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: then the default policy stays
}

// Under `mpirun -np N`, N > 1, the SPH is cut into strips along x, one per rank
// (sph/decomposition.hpp), the FNPF of a coupled case on every rank. A case without SPH
// has nothing for the ranks to divide: refused (exit 2) before anything is built.
static void check_ranks(const hywave::MpiEnvironment& mpi, const hywave::io::Case& c) {
  if (mpi.size() <= 1 || c.sph.present) return;
  throw hywave::InputError(std::vector<hywave::Diagnostic>{
      {"mpirun", 0, 0, "-np",
       fmt::format("{} MPI ranks: the ranks divide the SPH (docs/parallel.md), and this case has "
                   "no sph: section. Run an FNPF-only case on one rank: without mpirun, or with "
                   "mpirun -np 1 --bind-to none, and --threads N",
                   mpi.size())}});
}

// Under mpirun the launcher may bind the rank to fewer cores than it has threads (OpenMPI
// binds to one core for two ranks or fewer): its OpenMP threads would then share them.
static void warn_of_binding(const hywave::MpiEnvironment& mpi, int threads) {
  if (!mpi.initialised()) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return;
  const int bound = CPU_COUNT(&set);
  const int machine = static_cast<int>(std::thread::hardware_concurrency());
  const int wanted = threads > 0 ? threads : machine;
  if (bound >= wanted) return;
  std::cerr << fmt::format("hywave: the MPI launcher bound this rank to {} of the machine's {} cores, for "
                           "{} OpenMP threads: give mpirun --bind-to none (OpenMPI) to let them spread\n",
                           bound, machine, wanted);
}

// --threads: 0 (all cores) up to kThreadsPerCore threads per core of this machine (at most
// kMaxThreads): more only oversubscribes the cores, and libgomp cannot start tens of
// thousands of threads.
constexpr int kThreadsPerCore = 4, kMaxThreads = 1024;
static int max_threads() {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::min(kMaxThreads, kThreadsPerCore * cores);
}

// A stop before the run's loop (SIGTERM while the case is read or the models are built):
// nothing to go on from, nothing written.
static void stop_if_signalled(const hywave::MpiEnvironment& mpi, const char* phase) {
  const int sig = hywave::stop_signal();
  if (sig == 0) return;
  if (mpi.rank() == 0)
    std::cerr << fmt::format("hywave: stopped by signal {} {}; no run was started and nothing was written\n", sig, phase);
  std::exit(128 + sig);
}

// The command line: its options, as CLI11 fills them
struct Command {
  std::string case_path, out_dir;
  std::vector<std::string> sets;
  int threads = 0;
  bool quiet = false, resume = false, force = false;
  hywave::RunLimits limits;
  double max_memory_gb = 0.0;
  CLI::App* run = nullptr;
  CLI::App* check = nullptr;
};

static void add_options(CLI::App& app, Command& cmd) {
  app.require_subcommand(1);
  cmd.run = app.add_subcommand("run", "run a case");
  CLI::App* run = cmd.run;
  run->add_option("CASE", cmd.case_path, "case file (YAML)")->required();
  run->add_option("--out", cmd.out_dir, "output directory (default out/<case name>)");
  run->add_option("--set", cmd.sets, "override a case key, e.g. --set fnpf.domains.0.nx=900");
  run->add_option("--threads", cmd.threads, "OpenMP threads (default: all)")
      ->check(CLI::Validator(
          [](std::string& v) -> std::string {
            int n = 0;
            const bool ok = CLI::detail::lexical_cast(v, n) && n >= 0 && n <= max_threads();
            return ok ? std::string()
                      : fmt::format("--threads {}: give 0 (all cores) to {} ({} per core of this machine's {}, "
                                    "at most {})",
                                    v, max_threads(), kThreadsPerCore,
                                    std::max(1u, std::thread::hardware_concurrency()), kMaxThreads);
          },
          "0..N", "thread count"));
  run->add_flag("--quiet", cmd.quiet, "no progress line");
  run->add_flag("--resume", cmd.resume,
                "go on from the checkpoint in --out DIR (the same case; time.end may be raised)");
  cmd.check = app.add_subcommand("check", "validate a case and print derived quantities");
  cmd.check->add_option("CASE", cmd.case_path, "case file (YAML)")->required();
  cmd.check->add_option("--set", cmd.sets, "override a case key");
  for (CLI::App* sub : {run, cmd.check}) {
    sub->add_flag("--force", cmd.force,
                  "run (or pass) a case beyond the limits below; run: replace an earlier run's outputs in --out");
    sub->add_option("--max-particles", cmd.limits.particles, "refuse more SPH particles (default 2e7)");
    sub->add_option("--max-nodes", cmd.limits.nodes, "refuse more FNPF nodes (default 2e7)");
    sub->add_option("--max-steps", cmd.limits.steps, "refuse more time steps (default 1e8)");
    sub->add_option("--max-memory", cmd.max_memory_gb, "refuse more memory, GB (default 80 % of this machine's)");
  }
}

// `hywave run`: the folder locked, the models built, the run, and what to do next when it
// stopped or could not write (exit 128 + the signal, or 4)
// The coupling guide's warnings (app/coupling_advice.hpp): printed, never refused
static void print_advice(const std::string& case_path, const hywave::io::Case& c) {
  for (const auto& a : hywave::coupling_advice(c))
    std::cerr << fmt::format("{}: warning: '{}': {}\n", case_path, a.key, a.message);
}

static int run_case(const hywave::MpiEnvironment& mpi, const Command& cmd, hywave::io::Case c) {
  namespace fs = std::filesystem;
  const std::string out = cmd.out_dir.empty() ? "out/" + c.name : cmd.out_dir;
  if (!cmd.force) hywave::check_limits(hywave::derive(c), cmd.limits);
  const hywave::Communicator world = hywave::Communicator::world();
  hywave::RunFolder folder(out, world, cmd.resume, cmd.force);  // locked until the process ends
  warn_of_binding(mpi, cmd.threads);
  if (mpi.rank() == 0) print_advice(cmd.case_path, c);
  hywave::Simulation sim(std::move(c));
  stop_if_signalled(mpi, "while the models were built");
  hywave::RunOptions opt;
  opt.out_dir = cmd.out_dir;
  opt.threads = cmd.threads;
  opt.progress = !cmd.quiet;
  opt.resume = cmd.resume;
  // the command that goes on with this run (the same case, or it is refused)
  std::string again = (mpi.size() > 1 ? fmt::format("mpirun -np {} ", mpi.size()) : std::string()) +
                      "hywave run " + cmd.case_path + " --out " + out;
  for (const auto& s : cmd.sets) again += " --set '" + s + "'";
  if (cmd.threads > 0) again += fmt::format(" --threads {}", cmd.threads);
  const std::string state = out + "/checkpoint/state.bin";
  const bool checkpointed = fs::exists(state);
  try {
    const int signal = sim.run(opt);
    if (signal != 0 && mpi.rank() == 0) {
      if (fs::exists(state))
        std::cerr << fmt::format("hywave: stopped by signal {}; go on with: {} --resume\n", signal, again);
      else
        std::cerr << fmt::format("hywave: stopped by signal {} before the run's first step; there is no "
                                 "checkpoint to go on from: run it again with {} --force\n",
                                 signal, again);
    }
    return signal != 0 ? 128 + signal : 0;
  } catch (const hywave::OutputError& e) {
    if (mpi.rank() != 0) return 4;
    std::cerr << "hywave: " << e.what() << "\n";
    if (fs::exists(state))
      std::cerr << fmt::format("hywave: the last good checkpoint is {}{}; once the output can be written, go "
                               "on with: {} --resume\n",
                               state, checkpointed && cmd.resume ? " (the one resumed from, or later)" : "", again);
    else
      std::cerr << fmt::format("hywave: no checkpoint was written; once the output can be written, run "
                               "again with: {} --force\n", again);
    return 4;
  }
}

int main(int argc, char** argv) {
  use_passive_wait_policy(argv);
  hywave::MpiEnvironment mpi(argc, argv);  // MPI only under a launcher (core/mpi_environment.hpp)
  hywave::install_stop_handlers();  // before the case is read and the models are built
  std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit: writes fail (EFBIG, exit 4), not the process
  CLI::App app{"hywave: a coupled SPH / fully nonlinear potential-flow numerical wave tank"};
  Command cmd;
  add_options(app, cmd);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  const std::string& case_path = cmd.case_path;
  try {
    hywave::io::Case c = hywave::io::read_case(case_path, parse_overrides(cmd.sets));
    stop_if_signalled(mpi, "while the case was read");
    check_ranks(mpi, c);
    (void)hywave::rigid_body_configs(c);  // the bodies as the model takes them (InputError at bodies[i])
    cmd.limits.memory_bytes = cmd.max_memory_gb * 1e9;
    if (!cmd.check->parsed()) {
      hywave::refuse_unsimulated_bodies(c);  // before the run's folder is made: nothing written
      return run_case(mpi, cmd, std::move(c));
    }
    const hywave::Derived d = hywave::derive(c);
    if (!cmd.force) hywave::check_limits(d, cmd.limits);
    if (mpi.rank() != 0) return 0;  // one report per launch
    std::cout << fmt::format("{}: valid case '{}'\n", case_path, c.name);
    for (const auto& l : d.lines()) std::cout << "  " << l << "\n";
    print_advice(case_path, c);
    return 0;
  } catch (const hywave::InputError& e) {
    if (mpi.rank() != 0) return 2;  // one report per launch
    for (const auto& d : e.diagnostics()) {
      hywave::Diagnostic dd = d;
      if (dd.file.empty()) dd.file = case_path;
      std::cerr << dd.format() << "\n";
    }
    std::cerr << fmt::format("{} error(s); nothing was run\n", e.diagnostics().size());
    return 2;
  } catch (const hywave::ParameterError& e) {
    // a model's parameter that the assembly does not map to a case key: as the model names it
    for (const auto& p : e.problems())
      std::cerr << fmt::format("{}: error: {}: {}\n", case_path, p.parameter, p.message);
    std::cerr << fmt::format("{} error(s)\n", e.problems().size());
    return 2;
  } catch (const hywave::UnstableError& e) {
    if (mpi.rank() != 0) return 3;
    std::cerr << "hywave: " << e.what() << "\n";
    return 3;
  } catch (const hywave::OutputError& e) {
    if (mpi.rank() != 0) return 4;
    std::cerr << "hywave: " << e.what() << "\n";
    return 4;
  } catch (const std::exception& e) {
    std::cerr << "hywave: internal error: " << e.what() << "\n";
    return 1;
  }
}

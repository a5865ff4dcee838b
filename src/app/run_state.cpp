// The run's checkpoints and its resumption (app/simulation_impl.hpp, app/checkpoint.hpp).
#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/checkpoint.hpp"
#include "app/simulation_impl.hpp"
#include "app/stop_signal.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/mpi_environment.hpp"

namespace hywave {

namespace fs = std::filesystem;

void Simulation::Impl::states(Archive& a, RunState& rs) {
  a.section("ranks");
  a.expect(static_cast<std::int32_t>(comm.size()), "the number of MPI ranks (resume on the ranks the run was written by)");
  a(rs), a(*stepper), a(t_output);
}

// The run's state from DIR's checkpoint (refused: InputError, exit 2)
void Simulation::Impl::load(const std::string& dir, RunState& rs) {
  // every rank reads its own file; a refusal on any rank stops them all (rank 0 reports its
  // own, or which ranks' were refused)
  std::optional<InputError> refused;
  try {
    Archive a = Archive::for_loading(read_checkpoint(dir, c.physics_hash, comm.rank()));
    try {
      states(a, rs);
      if (!a.at_end()) throw ArchiveError("checkpoint: bytes left after the run's state");
    } catch (const std::exception& e) {  // a layout of another build, or a state that cannot be rebuilt
      throw InputError(std::vector<Diagnostic>{{checkpoint_path(dir, comm.rank()), 0, 0, "--resume", e.what()}});
    }
  } catch (const InputError& e) {
    refused = e;
  }
  if (comm.size() > 1) {
    const std::vector<double> bad = comm.gather(refused ? 1.0 : 0.0);
    std::string ranks;
    for (std::size_t r = 0; r < bad.size(); ++r)
      if (bad[r] > 0) ranks += (ranks.empty() ? "" : ", ") + checkpoint_path(dir, static_cast<int>(r));
    if (refused) throw *refused;
    if (!ranks.empty())
      throw InputError(std::vector<Diagnostic>{
          {checkpoint_path(dir, comm.rank()), 0, 0, "--resume",
           "another rank's checkpoint was refused (" + ranks + "): resume on the ranks the run was "
           "written by, from their own files"}});
    // the ranks' files of one checkpoint (a run killed between their renames leaves two)
    if (comm.max(static_cast<double>(rs.step)) != -comm.max(-static_cast<double>(rs.step)))
      throw InputError(std::vector<Diagnostic>{
          {checkpoint_path(dir, comm.rank()), 0, 0, "--resume",
           "the ranks' checkpoint files are of different steps: put each rank's state.*prev.bin "
           "back as its .bin, or start afresh"}});
  } else if (refused) {
    throw *refused;
  }
}

void Simulation::Impl::open_log(const std::string& dir, const RunState& rs, bool resumed) {
  fs::create_directories(dir + "/fields");
  if (!comm.root()) return;  // one log per run: rank 0's
  log.open(dir + "/log.txt", resumed ? std::ios::app : std::ios::trunc);
  if (!log) throw std::runtime_error("cannot write to output directory " + dir);
  if (resumed) {
    log << fmt::format("resumed at t = {:.6g} s, step {}, from {}\n", rs.t, rs.step, checkpoint_path(dir));
    if (rs.end_off_grid)
      log << fmt::format("the earlier part ended at t = {:.6g} s, between two gauge times: its last "
                         "step landed there, so the steps from here differ from those of a run "
                         "that never ended (a raised time.end continues a run exactly when the "
                         "earlier end is a gauge time)\n",
                         rs.t);
  } else {
    log << "hywave run " << c.file << "\ncase " << c.name << "\n";
    for (const auto& l : derived.lines()) log << l << "\n";
  }
  log.flush();
}

// The run as it stands, between steps: the outputs flushed, their extents and the wall
// time so far saved with the models.
void Simulation::Impl::checkpoint(const std::string& dir, RunState& rs, CsvRecorders& csv, Fields& f,
                                  double wall) {
  const double w0 = wall_now();
  rs.files = csv.extents();
  if (f.sph) rs.pvd_sph = f.sph->entries();
  if (f.fnpf) rs.pvd_fnpf = f.fnpf->entries();
  const double wall_before = rs.wall;
  rs.wall = wall;
  Archive a = Archive::for_saving();
  states(a, rs);
  rs.wall = wall_before;
  write_checkpoint(dir, c.physics_hash, a.bytes(), comm.rank(), [this] { comm.barrier(); });
  checkpoint_t = rs.t;
  checkpoint_step = rs.step;
  log << fmt::format("checkpoint at t = {:.6g} s, step {} ({:.1f} MB, {:.2f} s)\n", rs.t, rs.step,
                     a.bytes().size() / 1e6, wall_now() - w0);
  log.flush();
}

// A checkpoint that may fail (a full disk): logged, and the run goes on (the last good one
// stays); false when it failed. Under MPI a failure on any rank fails it on all.
bool Simulation::Impl::try_checkpoint(const std::string& dir, RunState& rs, CsvRecorders& csv, Fields& f,
                                      double wall) {
  std::string error;
  try {
    checkpoint(dir, rs, csv, f, wall);
  } catch (const std::exception& e) {
    error = e.what();
    log << "could not write the checkpoint: " << error << "\n";
    log.flush();
    std::cerr << "\nhywave: could not write the checkpoint: " << error << "\n";
  }
  const bool ok = comm.size() > 1 ? comm.max(error.empty() ? 0.0 : 1.0) == 0.0 : error.empty();
  if (!ok && error.empty()) checkpoint_step = -1;  // another rank's part is missing: no whole checkpoint
  return ok;
}

// Resume: the checkpoint, its time against time.end and the outputs' extents checked
// before anything in DIR is touched; a fresh run: the schedule's tolerance, and no other
// run's checkpoint left behind. False: the checkpoint is at time.end, nothing to run.
bool Simulation::Impl::begin(const std::string& dir, RunState& rs, bool resume, double t_end) {
  if (resume) {
    load(dir, rs);
    checkpoint_t = rs.t;
    checkpoint_step = rs.step;
    if (rs.t > t_end + rs.eps)
      throw InputError(std::vector<Diagnostic>{
          {c.file, 0, 0, "time.end",
           fmt::format("{} s is before the checkpoint's time, t = {:.6g} s: --resume goes on from the "
                       "checkpoint, so give a time.end after it (--set time.end=...)",
                       t_end, rs.t)}});
    if (rs.t >= t_end - rs.eps) return false;
    ++rs.resumes;
    if (comm.root()) CsvRecorder::check_extents(dir, rs.files);
  } else {
    rs.eps = 1e-9 * std::max(1.0, t_end);
    std::error_code ec;
    if (comm.root()) fs::remove_all(dir + "/checkpoint", ec);
    comm.barrier();  // (before any rank writes one)
  }
  open_log(dir, rs, resume);
  write_running(dir);
  return true;
}

}  // namespace hywave

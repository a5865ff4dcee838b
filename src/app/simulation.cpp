#include "app/simulation.hpp"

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

#include "app/assemble.hpp"
#include "app/checkpoint.hpp"
#include "app/recorders.hpp"
#include "app/stepper.hpp"
#include "app/stop_signal.hpp"
#include "core/archive.hpp"
#include "core/atomic_file.hpp"
#include "core/communicator.hpp"
#include "core/error.hpp"
#include "core/mpi_environment.hpp"
#include "core/timer.hpp"
#include "coupling/far_field.hpp"
#include "coupling/sph_open.hpp"
#include "coupling/two_way.hpp"
#include "io/case_checks.hpp"
#include "io/vtk.hpp"
#include "sph/flume.hpp"
#include "waves/ramp.hpp"

namespace hywave {

namespace fs = std::filesystem;

struct RunState;

// A stop signal while the SPH settles (before t = 0): the run ends with no checkpoint
struct SettlingStopped {
  int signal;
};
using StopQuery = std::function<int()>;  // the stop signal, agreed by the ranks (0: none)

struct Simulation::Impl : Models {
  io::Case c;
  Derived derived;
  std::unique_ptr<Stepper> stepper;  // the models above, one step at a time
  Communicator comm;  // the ranks: one, or the SPH's strips under mpirun (main.cpp)
  Stopwatch t_output;
  std::ofstream log;

  CsvRecorders csv_recorders(const std::string& dir, RunState& rs, const Extents* resume);
  void settle(RunState& rs, bool progress, const StopQuery& stop);
  double fnpf_mass() const;
  double sph_mass() const;
  std::string split(double wall) const;
  void write_summary(const std::string& dir, const RunState& rs, const std::string& status,
                     const std::string& failure, int stopped_by, double wall);
  void write_running(const std::string& dir);
  struct Fields;
  void write_fields(const std::string& dir, Fields& f, RunState& rs, double t);
  void checkpoint(const std::string& dir, RunState& rs, CsvRecorders& csv, Fields& f, double wall);
  double next_stop(const RunState& rs, double t_end, double eps) const;
  void states(Archive& a, RunState& rs);  // the run's state, in one order both ways
  void load(const std::string& dir, RunState& rs);
  void open_log(const std::string& dir, const RunState& rs, bool resumed);
  void start(RunState& rs, bool progress, const StopQuery& stop);
  bool begin(const std::string& dir, RunState& rs, bool resume, double t_end);
  bool try_checkpoint(const std::string& dir, RunState& rs, CsvRecorders& csv, Fields& f, double wall);
  void last_fields(const std::string& dir, Fields& f, RunState& rs, bool failed, double t_failed);
  // the last checkpoint written (or resumed from) by this run: its time and step; step < 0: none
  double checkpoint_t = 0.0;
  std::int64_t checkpoint_step = -1;
  void make_stepper() {
    std::vector<fnpf::Tank*> mtanks;
    for (auto& k : tanks) mtanks.push_back(k.get());
    if (two_way)
      stepper = make_coupled_stepper(*two_way, *flume, mtanks, *open);
    else if (flume)
      stepper = make_sph_stepper(*flume, open.get());
    else
      stepper = make_fnpf_stepper(mtanks, derived.dt);
  }

  const sph::StripDecomposition* strips() const { return flume ? flume->decomposition() : nullptr; }
  // a CSV row's time: microseconds, or finer when the outputs come more often than every
  // 1e-3 s, so that no two rows show the same time
  std::string stamp(double t) const {
    const double every = c.fields_every > 0 ? std::min(c.gauges_every, c.fields_every) : c.gauges_every;
    const int digits = every >= 1e-3 ? 6 : std::min(15, static_cast<int>(std::ceil(-std::log10(every))) + 3);
    return fmt::format("{:.{}f}", t, digits);
  }
  // whether this rank gives the value at x (one rank: always)
  bool gives(double x) const { return !strips() || strips()->owns(x); }

  bool in_sph(double x) const {
    return flume && x >= c.sph.x_min - 1e-12 && x <= c.sph.x_max + 1e-12;
  }

  // SPH where it covers x, else the FNPF
  // at time t, the flume's time: with multi-rate stepping the FNPF runs up to one of its
  // steps ahead, so its gauges and probes are interpolated in time between its last two
  // states (the far field's records; linear: at most (omega dt_F)^2/8 of the amplitude low,
  // 5e-4 at T/100); the FNPF's own state would put them up to one FNPF step early.
  double eta_at(double x, double t) const {
    if (in_sph(x) || (flume && tanks.empty())) return flume->eta_at(x);
    const int d = tank_of(x);
    if (d < 0) return std::nan("");
    return far ? far->eta(x, t) : tanks[d]->eta_at(x);
  }

  // p, u, w at a probe: SPH where it covers the point; FNPF gives u, w only
  void probe(double x, double z, double t, double& p, double& u, double& w) const {
    p = u = w = std::nan("");
    if (in_sph(x) || (flume && tanks.empty())) {
      if (!flume->probe(x, z, p, u, w)) p = u = w = std::nan("");
      return;
    }
    const int k = tank_of(x);
    if (k < 0 || z > eta_at(x, t)) return;
    if (far) {
      const waves::Velocity v = far->velocity(x, z, t);
      u = v.u, w = v.w;
    } else {
      tanks[k]->velocity_at(x, z, u, w);
    }
  }

  io::VtuFormat vtu_format() const {
    return c.fields_format == "ascii" ? io::VtuFormat::ascii
           : c.fields_format == "binary" ? io::VtuFormat::binary
                                         : io::VtuFormat::compressed;
  }
  io::VtuReals vtu_reals() const { return c.fields_precision == "double" ? io::VtuReals::double_ : io::VtuReals::single; }

  // fields/sph_NNNNNN.vtu; under MPI each rank's particles (its water and the ghosts in
  // its strip) in sph_NNNNNN_<rank>.vtu, and rank 0's sph_NNNNNN.pvtu of them all.
  // pvd: rank 0's collection (nullptr on the others)
  void write_particles(const std::string& dir, io::PvdCollection* pvd, int index, double t) {
    ScopedTimer st(t_output);
    flume->detect_free_surface();
    const sph::Particles& P = flume->particles();
    const sph::StripDecomposition* d = strips();
    io::VtuPiece piece;
    std::vector<double> p, rho, u, w, kind, fs, id;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (d && !(sph::owned_water(P.kind[i]) || (P.kind[i] == sph::Kind::ghost && d->owns(P.x[i])))) continue;
      piece.cells.push_back({static_cast<int>(piece.x.size())});
      piece.x.push_back(P.x[i]), piece.z.push_back(P.z[i]);
      p.push_back(P.p[i]), rho.push_back(P.rho[i]), u.push_back(P.u[i]), w.push_back(P.w[i]);
      kind.push_back(static_cast<double>(P.kind[i]));
      fs.push_back(P.free_surface[i]);
      id.push_back(static_cast<double>(P.id[i]));
    }
    piece.point_data = {{"p", p}, {"rho", rho}, {"u", u}, {"w", w}, {"kind", kind}, {"free_surface", fs}, {"id", id}};
    piece.integers = {"kind", "free_surface", "id"};
    const std::string name = fmt::format("sph_{:06d}.vtu", index);
    if (!d) {
      io::write_vtu(dir + "/fields/" + name, {piece}, vtu_format(), vtu_reals());
      pvd->add(t, name);
      return;
    }
    io::write_vtu(dir + "/fields/" + fmt::format("sph_{:06d}_{}.vtu", index, comm.rank()), {piece},
                  vtu_format(), vtu_reals());
    if (!comm.root()) return;
    std::vector<std::string> pieces;
    for (int r = 0; r < comm.size(); ++r) pieces.push_back(fmt::format("sph_{:06d}_{}.vtu", index, r));

    const std::string all = fmt::format("sph_{:06d}.pvtu", index);
    io::write_pvtu(dir + "/fields/" + all, pieces, io::vtu_point_types(piece, vtu_format(), vtu_reals()),
                   io::vtu_points_type(vtu_format(), vtu_reals()));
    pvd->add(t, all);
  }

  void write_grids(const std::string& dir, io::PvdCollection& pvd, int index, double t) {
    ScopedTimer st(t_output);
    std::vector<io::VtuPiece> pieces;
    for (const auto& tank : tanks) {
      const auto& g = tank->grid();
      const int nx = g.nx, nz = g.nz, a = g.a;
      io::VtuPiece p;
      std::vector<double> Phi(nx * nz), eta(nx * nz), phis(nx * nz);
      const auto& u = tank->nodal_u();
      const auto& w = tank->nodal_w();
      for (int i = 0; i < nx; ++i) {
        const double h = tank->depth()[i], D = tank->eta()[i] + h;
        for (int j = 0; j < nz; ++j) {
          p.x.push_back(g.x(i));
          p.z.push_back(g.sigma[j] * D - h);
          Phi[i * nz + j] = tank->Phi()[(i + a) * nz + j];
          eta[i * nz + j] = tank->eta()[i];
          phis[i * nz + j] = tank->phi_s()[i];
        }
      }
      for (int i = 0; i + 1 < nx; ++i)
        for (int j = 0; j + 1 < nz; ++j)
          p.cells.push_back({i * nz + j, (i + 1) * nz + j, (i + 1) * nz + j + 1, i * nz + j + 1});
      p.point_data = {{"Phi", Phi}, {"u", u}, {"w", w}, {"eta", eta}, {"phi_s", phis}};
      pieces.push_back(std::move(p));
    }
    const std::string name = fmt::format("fnpf_{:06d}.vtu", index);
    io::write_vtu(dir + "/fields/" + name, pieces, vtu_format(), vtu_reals());
    pvd.add(two_way ? two_way->fnpf_time() : t, name);  // multi-rate: the FNPF's own time
  }
};

// Each rank's strip lies in the SPH domain and holds water (at least a column of particles):
// with more ranks than the domain has room for between the places the cuts keep away from
// (the walls, structures, chambers and open zones: docs/parallel.md), refused (exit 2)
static void check_strips(const sph::StripDecomposition& d, const io::Case& c) {
  const std::vector<double>& cuts = d.cuts();
  const int n = static_cast<int>(cuts.size()) - 1;
  int empty = 0;
  double narrowest = INFINITY;
  for (int r = 0; r < n; ++r) {
    const double lo = r == 0 ? c.sph.x_min : cuts[r], hi = r == n - 1 ? c.sph.x_max : cuts[r + 1];
    narrowest = std::min(narrowest, hi - lo);
    empty += hi - lo < c.sph.dx || lo < c.sph.x_min - 1e-12 || hi > c.sph.x_max + 1e-12;
  }
  if (empty == 0) return;
  throw InputError(std::vector<Diagnostic>{
      {"mpirun", 0, 0, "-np",
       fmt::format("{} MPI ranks: cut into {} strips, the SPH domain [{}, {}] leaves {} of them without a column "
                   "of water (the narrowest {:.3g} m, dx = {}): the cuts keep away from the walls, structures, "
                   "chambers and open zones (docs/parallel.md); use fewer ranks",
                   n, n, c.sph.x_min, c.sph.x_max, empty, std::max(0.0, narrowest), c.sph.dx)}});
}

Simulation::Simulation(io::Case c) : impl_(std::make_unique<Impl>()) {
  impl_->c = std::move(c);
  impl_->derived = derive(impl_->c);
  assemble_into(*impl_, impl_->c);
  impl_->comm = Communicator::world();
  // mpirun -np N: the SPH's strips, one per rank (main.cpp refuses the cases they do not
  // carry). Each open end's open zone and interface fits stay on one rank; the strips
  // exchange after the open boundaries' update; the FNPF runs on every rank, from the same
  // feedback (docs/parallel.md).
  Impl& m = *impl_;
  if (m.comm.size() > 1 && m.flume) {
    std::vector<std::array<double, 2>> keep_out;
    const bool open_ends = m.open && !m.open->empty();
    const double halo = m.flume->keep_out_margin();
    if (open_ends) {
      const double dx = m.c.sph.dx;
      // an end's open zone, the fits at its interface (a Gaussian support, 3h, into the
      // relaxation zone) and the margin; the relaxation zone beyond may be cut
      // (OpenEnd::relax reads its columns over all ranks)
      for (const auto& e : m.open->ends()) {
        const auto& g = e->geometry();
        const double reach = g.open_width() + 3.0 * m.flume->solver().config().h() + 4.0 * dx + halo;
        keep_out.push_back(g.side > 0 ? std::array<double, 2>{g.x_outer, g.x_outer + reach}
                                      : std::array<double, 2>{g.x_outer - reach, g.x_outer});
      }
      m.open->set_ranks(&m.comm);
    }
    m.flume->distribute(m.comm, m.c.sph.balance_every, m.c.sph.balance_relaxation, keep_out, !open_ends);
    check_strips(*m.flume->decomposition(), m.c);
  }
  impl_->make_stepper();
}

Simulation::~Simulation() = default;

// What a run carries besides the models' states: the output schedule, the ledgers'
// starting values, the counts and the outputs' extents (checkpointed with the models).
struct RunState {
  std::int64_t step = 0;
  double t = 0.0, next_gauge = 0.0, next_field = 0.0, next_checkpoint = 0.0, last_field_t = -1.0;
  std::int32_t field_index = 0;
  double particle_sum = 0.0;
  double M0 = 0.0, M0_sph = 0.0, M0_fnpf = 0.0;
  std::uint64_t particles0 = 0;
  double wall = 0.0;         // wall seconds of the run up to the checkpoint
  std::int32_t resumes = 0;  // how often the run was resumed
  bool settled = false;
  std::int64_t settle_steps = 0;
  double settle_kinetic_peak = 0.0, settle_kinetic_end = 0.0, settle_wall = 0.0, open_settle = 0.0;
  Extents files;  // the CSVs' extents
  std::vector<std::pair<double, std::string>> pvd_sph, pvd_fnpf;
  std::vector<std::int64_t> probe_dry;  // per probe: samples above the surface (NaN rows)
  std::int64_t samples = 0;             // rows written
  double eps = 0.0;  // time tolerance of the output schedule, fixed at the run's start
  bool end_off_grid = false;  // the run completed at a time.end between output times
  void serialize(Archive& a) {
    a.section("run");
    a(step), a(t), a(next_gauge), a(next_field), a(next_checkpoint), a(last_field_t);
    a(field_index), a(particle_sum), a(M0), a(M0_sph), a(M0_fnpf), a(particles0), a(wall);
    a(resumes), a(settled), a(settle_steps), a(settle_kinetic_peak), a(settle_kinetic_end);
    a(settle_wall), a(open_settle), a(files), a(pvd_sph), a(pvd_fnpf), a(probe_dry), a(samples), a(eps), a(end_off_grid);
  }
};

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

// A fresh run: the settling, the ledger's start and the output schedule
void Simulation::Impl::start(RunState& rs, bool progress, const StopQuery& stop) {
  if (flume && c.sph.settle_time > 0) settle(rs, progress, stop);
  rs.M0_sph = sph_mass();
  rs.M0_fnpf = fnpf_mass();
  rs.M0 = rs.M0_fnpf + rs.M0_sph;
  rs.particles0 = flume ? flume->fluid_count() : 0;
  rs.next_gauge = c.gauges_every;
  if (c.fields_every > 0) rs.next_field = c.fields_every;
  rs.next_checkpoint = c.checkpoint_every;
}

// The CSV recorders of the case's outputs, each with its row
CsvRecorders Simulation::Impl::csv_recorders(const std::string& dir, RunState& rs, const Extents* resume) {
  CsvRecorders out;
  std::string names;
  for (const auto& g : c.gauges) names += "," + g.name;
  out.add(std::make_unique<CsvRecorder>(dir, "gauges.csv", "t" + names + "\n", [this](std::ostream& o, double t) {
    o << stamp(t);
    std::vector<double> eta;
    std::vector<std::uint8_t> mine;
    for (const auto& g : c.gauges) {
      mine.push_back(gives(g.x));
      eta.push_back(mine.back() ? eta_at(g.x, t) : 0.0);
    }
    comm.from_owners(eta, mine);
    for (double e : eta) o << fmt::format(",{:.8e}", e);
    o << "\n";
  }, resume, comm.root()));
  if (theory)
    out.add(std::make_unique<CsvRecorder>(dir, "theory.csv", "t" + names + "\n", [this](std::ostream& o, double t) {
      o << stamp(t);
      for (const auto& g : c.gauges) o << fmt::format(",{:.8e}", theory->eta(g.x, t));
      o << "\n";
    }, resume, comm.root()));
  if (!c.probes.empty()) {
    std::string h = "t";
    for (const auto& p : c.probes) h += "," + p.name + ".p," + p.name + ".u," + p.name + ".w";
    rs.probe_dry.resize(c.probes.size(), 0);
    out.add(std::make_unique<CsvRecorder>(dir, "probes.csv", h + "\n", [this, &rs](std::ostream& o, double t) {
      o << stamp(t);
      std::vector<double> v(3 * c.probes.size(), 0.0);
      std::vector<std::uint8_t> mine(v.size(), 0);
      for (std::size_t k = 0; k < c.probes.size(); ++k)
        if (gives(c.probes[k].x)) {
          probe(c.probes[k].x, c.probes[k].z, t, v[3 * k], v[3 * k + 1], v[3 * k + 2]);
          mine[3 * k] = mine[3 * k + 1] = mine[3 * k + 2] = 1;
        }
      comm.from_owners(v, mine);
      for (std::size_t k = 0; k < c.probes.size(); ++k) {
        if (std::isnan(v[3 * k + 1])) ++rs.probe_dry[k];
        o << fmt::format(",{:.8e},{:.8e},{:.8e}", v[3 * k], v[3 * k + 1], v[3 * k + 2]);
      }
      o << "\n";
    }, resume, comm.root()));
  }
  // SPH: energy budget (kinetic, potential, compressible)
  if (flume)
    out.add(std::make_unique<CsvRecorder>(
        dir, "energy.csv", "t,kinetic,potential,compressible,total,particles,mass\n",
        [this](std::ostream& o, double t) {
          const auto e = flume->energy();
          o << stamp(t) << fmt::format(",{:.10e},{:.10e},{:.10e},{:.10e},{},{:.10e}\n", e.kinetic,
                           e.potential, e.compressible, e.total(), flume->fluid_count(), flume->fluid_mass());
        }, resume, comm.root()));
  // SPH: the work of each term of the right-hand side (output.budget; sph/dissipation.hpp)
  if (flume && flume->budget())
    out.add(std::make_unique<CsvRecorder>(
        dir, "sph_budget.csv",
        "t,viscous,viscous_walls,delta,delta_walls,pressure,pressure_walls,air,viscous_structures,delta_structures,"
        "pressure_structures\n",
        [this](std::ostream& o, double t) {
          const auto w = flume->budget()->work();
          o << stamp(t);
          for (double v : w.values()) o << fmt::format(",{:.10e}", v);
          o << "\n";
        }, resume, comm.root()));
  // Structures: the force per metre width on each body and its moment about its centroid
  if (flume && flume->structures()) {
    std::string h = "t";
    for (const auto& b : flume->structures()->bodies()) h += "," + b.name + ".fx," + b.name + ".fz," + b.name + ".my";
    out.add(std::make_unique<CsvRecorder>(dir, "structures.csv", h + "\n", [this](std::ostream& o, double t) {
      o << stamp(t);
      for (const auto& f : flume->structure_forces()) o << fmt::format(",{:.8e},{:.8e},{:.8e}", f.fx, f.fz, f.my);
      o << "\n";
    }, resume, comm.root()));
  }
  // Chambers: the mean level under each, the air flux out, the pressure and the power
  if (flume && flume->chambers()) {
    std::string h = "t";
    for (const auto& k : flume->chambers()->configs())
      h += "," + k.name + ".level," + k.name + ".flux," + k.name + ".pressure," + k.name + ".power," + k.name +
           ".flux_w";
    out.add(std::make_unique<CsvRecorder>(dir, "chamber.csv", h + "\n", [this](std::ostream& o, double t) {
      o << stamp(t);
      for (const auto& s : flume->chambers()->states())
        o << fmt::format(",{:.8e},{:.8e},{:.8e},{:.8e},{:.8e}", s.level, s.flux, s.pressure, s.power(), s.flux_w);
      o << "\n";
    }, resume, comm.root()));
  }
  // Open ends: each end's far-field inflow and the SPH's net mass in through it, and the
  // return current (docs/case-format.md, open_boundary.csv)
  if (open && !open->empty()) {
    std::string h = "t";
    for (const auto& e : open->ends()) {
      const std::string side = e->geometry().side > 0 ? "left" : "right";
      h += "," + side + "_q_below," + side + "_q_above," + side + "_mass_in";
    }
    // the SPH's mass and momentum with the open boundaries' ledger: mass = M0_sph +
    // mass_in - mass_out, residual its relative error (the paper's Fig. 25)
    out.add(std::make_unique<CsvRecorder>(
        dir, "sph_ledger.csv",
        "t,mass,momentum_x,momentum_z,mass_in,mass_out,surface_mass_in,surface_mass_out,residual\n",
        [this, &rs](std::ostream& o, double t) {
          const auto L = open->ledger();
          const double m = flume->fluid_mass();
          const auto M = flume->momentum();
          o << stamp(t) << fmt::format(",{:.12e},{:.10e},{:.10e},{:.10e},{:.10e},{:.10e},{:.10e},{:.4e}\n", m, M[0],
                           M[1], L.mass_in, L.mass_out, L.surface_mass_in, L.surface_mass_out,
                           (m - (rs.M0_sph + L.mass_in - L.mass_out)) / rs.M0_sph);
        }, resume, comm.root()));
    out.add(std::make_unique<CsvRecorder>(dir, "open_boundary.csv", h + ",U_r\n", [this](std::ostream& o, double t) {
      o << stamp(t);
      const std::vector<coupling::EndInflow> q = open->far_inflow_per_end(t);
      const std::vector<double> net = open->net_inflow_per_end();
      for (std::size_t k = 0; k < q.size(); ++k)
        o << fmt::format(",{:.8e},{:.8e},{:.8e}", q[k].below, q[k].above, net[k]);
      const auto* rc = open->return_current();
      o << fmt::format(",{:.8e}\n", rc ? rc->velocity() : 0.0);
    }, resume, comm.root()));
  }
  return out;
}

// sph.settle_time: the SPH settles before t = 0 (sph::Flume::settle); the run, its ledger
// and its outputs start after it
void Simulation::Impl::settle(RunState& rs, bool progress, const StopQuery& stop) {
  // default: about the critical damping 1 / (2 omega_1) of the SPH domain's gravest
  // seiche, omega_1 = pi sqrt(g d) / (2 L) with one end held (open) and one wall: slower
  // damping lets the seiche ring, faster freezes the particles' rearrangement
  const double depth = c.max_depth(c.sph.x_min, c.sph.x_max);
  const double tau = c.sph.settle_damping_time > 0
                         ? c.sph.settle_damping_time
                         : (c.sph.x_max - c.sph.x_min) / (M_PI * std::sqrt(c.gravity * depth));
  const double w0 = wall_now();
  double last_progress = w0;
  // after each step: the open boundaries, a stop signal (SettlingStopped), the progress line
  const auto between_steps = [&, this](double dt) {
    if (open) coupling::open_boundary_step(*open, *flume, dt);
    if (const int sig = stop()) throw SettlingStopped{sig};
    const double now = wall_now();
    if (progress && comm.root() && now - last_progress > c.progress_every) {
      std::cerr << fmt::format("\r[hywave] settling t = {:8.3f} / 0 s (sph.settle_time {:.4g} s) ", flume->time(),
                               c.sph.settle_time)
                << std::flush;
      last_progress = now;
    }
  };
  const sph::Flume::SettleReport settled = flume->settle(c.sph.settle_time, tau, between_steps);  // timed apart
  if (progress && comm.root() && last_progress > w0) std::cerr << "\n";
  rs.settled = true;
  rs.settle_steps = settled.steps;
  rs.settle_kinetic_peak = settled.kinetic_peak;
  rs.settle_kinetic_end = settled.kinetic_end;
  rs.settle_wall = wall_now() - w0;
  if (open) rs.open_settle = open->timer().seconds();
  if (open) open->reset_ledger();
  log << fmt::format("settled the SPH over {:.4g} s (damping time {:.3g} s): {} steps, kinetic "
                     "energy peak {:.3e} J/m, {:.3e} J/m at the end, {:.1f} s wall\n",
                     c.sph.settle_time, tau, settled.steps, settled.kinetic_peak, settled.kinetic_end,
                     rs.settle_wall);
  log.flush();
}

// FNPF: rho * water volume; SPH: the fluid particles' mass; coupled: both (the ledger
// holds for their sum, and summary.json gives each)
double Simulation::Impl::fnpf_mass() const {
  double v = 0;
  for (const auto& t : tanks) v += t->volume();
  return c.rho0 * v;
}
double Simulation::Impl::sph_mass() const { return flume ? flume->fluid_mass() : 0.0; }

// coupled: the wall time per model (the paper's Table 2), for the progress line
std::string Simulation::Impl::split(double wall) const {
  if (!two_way) return "";
  const double tc = open->timer().seconds() + two_way->exchange_timer().seconds();
  return fmt::format(" SPH {:.0f}% FNPF {:.0f}% coupling {:.0f}%",
                     100 * (two_way->sph_timer().seconds() - open->timer().seconds()) / wall,
                     100 * two_way->fnpf_timer().seconds() / wall, 100 * tc / wall);
}

// summary.json "mpi": the strips' cuts now and, per rank, its particles, halo and messages
// (the exchange's cost, docs/parallel.md). Collective.
static void mpi_report(nlohmann::json& j, const sph::StripDecomposition& d, std::int64_t steps) {
  const Communicator& comm = d.comm();
  const sph::DecompositionStats& s = d.stats();
  const std::vector<double>& cuts = d.cuts();
  j["cuts"] = std::vector<double>(cuts.begin() + 1, cuts.end() - 1);
  j["halo_width"] = d.config().halo;
  j["balance_every"] = d.config().balance_every;
  j["balancings"] = s.balancings;
  const double per_step = steps > 0 ? 1.0 / static_cast<double>(steps) : 0.0;
  const double ex = s.exchanges > 0 ? 1.0 / static_cast<double>(s.exchanges) : 0.0;
  const auto each = [&](double v) { return comm.gather(v); };
  j["per_rank"] = {{"halo_copies_mean", each(static_cast<double>(s.halo_sum) * ex)},
                   {"refreshes_per_step", each(static_cast<double>(s.refreshes) * per_step)},
                   {"messages_per_step", each(static_cast<double>(s.messages) * per_step)},
                   {"refresh_bytes_per_step", each(s.refresh_bytes * per_step)},
                   {"exchange_bytes_per_step", each(s.exchange_bytes * per_step)},
                   {"migrated_per_step", each(static_cast<double>(s.migrated) * per_step)},
                   {"wait_seconds", each(comm.wait().seconds())}};
}

// decomposition.csv: each load balancing's time, cuts, and the ranks' work [s] and particles
static void write_balance_history(const std::string& dir, const sph::StripDecomposition& d) {
  std::ostringstream f;
  const int n = d.comm().size();
  f << "t";
  for (int k = 1; k < n; ++k) f << ",cut_" << k;
  for (int r = 0; r < n; ++r) f << ",work_" << r;
  for (int r = 0; r < n; ++r) f << ",particles_" << r;
  f << "\n";
  for (const auto& h : d.history()) {
    f << fmt::format("{:.6f}", h.t);
    for (int k = 1; k < n; ++k) f << fmt::format(",{:.6f}", h.cuts[k]);
    for (double w : h.work) f << fmt::format(",{:.6e}", w);
    for (double p : h.particles) f << fmt::format(",{:.0f}", p);
    f << "\n";
  }
  write_file_atomic(dir + "/decomposition.csv", f.str());
}

void Simulation::Impl::write_summary(const std::string& dir, const RunState& rs, const std::string& status,
                                     const std::string& failure, int stopped_by, double wall) {
  const double t = rs.t;
  const std::int64_t step = rs.step;
  nlohmann::json js;
  js["case"] = c.name;
  js["status"] = status;
  if (!failure.empty()) js["failure"] = failure;
  if (stopped_by)
    js["stopped_by"] = stopped_by == SIGTERM   ? "SIGTERM"
                       : stopped_by == SIGINT  ? "SIGINT"
                       : stopped_by == SIGUSR1 ? "SIGUSR1"
                       : stopped_by == SIGUSR2 ? "SIGUSR2"
                                               : "signal";
  js["steps"] = step;
  js["simulated_time"] = t;
  js["wall_seconds"] = wall;  // all parts of the run (resumes included)
  js["resumes"] = rs.resumes;
  // the checkpoint to go on from: the last one written, which is of the final state unless
  // the run failed (unstable, or an output that could not be written)
  if (checkpoint_step >= 0)
    js["checkpoint"] = {{"file", "checkpoint/state.bin"}, {"time", checkpoint_t}, {"step", checkpoint_step}};
  js["threads"] = omp_get_max_threads();  // OpenMP threads the run had
  js["mpi"] = {{"ranks", comm.size()}, {"library", MpiEnvironment::library()}};
  if (const sph::StripDecomposition* d = strips()) mpi_report(js["mpi"], *d, step);
  {
    // the wait policy libgomp read at start (hywave sets passive unless the user chose)
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const char* spin = std::getenv("GOMP_SPINCOUNT");
    js["omp_wait_policy"] = policy ? std::string(policy)
                                   : spin ? "GOMP_SPINCOUNT=" + std::string(spin) : "default";
  }
  const std::size_t particles1 = flume ? flume->fluid_count() : 0;
  js["particles"] = {{"initial", rs.particles0}, {"final", particles1},
                     {"mean", step > 0 ? rs.particle_sum / step : double(rs.particles0)}};
  stepper->report(js, step, rs.open_settle);  // dt, timers, sph, fnpf
  js["timers"]["output"] = t_output.seconds();
  const double t_sph = js["timers"]["sph"].get<double>() + js["timers"]["coupling"].get<double>() -
                       (two_way ? two_way->exchange_timer().seconds() : 0.0);
  js["particle_steps_per_second"] = t_sph > 0 ? rs.particle_sum / t_sph : 0.0;
  if (rs.settled)
    js["sph"]["settle"] = {{"time", c.sph.settle_time},
                           {"steps", rs.settle_steps},
                           {"kinetic_peak", rs.settle_kinetic_peak},
                           {"kinetic_end", rs.settle_kinetic_end},
                           {"wall_seconds", rs.settle_wall}};
  // net_inflow: what the FNPF relaxation zones or the SPH open boundaries added (SPH
  // flumes with walls are closed)
  double inflow_fnpf = 0.0;
  for (const auto& tank : tanks) inflow_fnpf += c.rho0 * tank->relaxation_inflow();
  const double in_sph = open ? open->net_inflow() : 0.0, inflow = inflow_fnpf + in_sph;
  const double M1_sph = sph_mass(), M1_fnpf = fnpf_mass(), M1 = M1_sph + M1_fnpf;
  js["mass"] = {{"initial", rs.M0}, {"final", M1}, {"net_inflow", inflow},
                {"relative_error", (M1 - rs.M0 - inflow) / rs.M0}};
  if (two_way)
    js["mass_by_model"] = {
        {"sph", {{"initial", rs.M0_sph}, {"final", M1_sph}, {"net_inflow", in_sph},
                 {"relative_error", (M1_sph - rs.M0_sph - in_sph) / rs.M0_sph}}},
        {"fnpf", {{"initial", rs.M0_fnpf}, {"final", M1_fnpf}, {"net_inflow", inflow_fnpf},
                  {"relative_error", (M1_fnpf - rs.M0_fnpf - inflow_fnpf) / rs.M0_fnpf}}}};
  nlohmann::json gj = nlohmann::json::array();
  for (const auto& g : c.gauges) gj.push_back({{"name", g.name}, {"x", g.x}});
  js["gauges"] = gj;
  // a probe above the water (or outside every model) writes NaN: how often, and the log says so
  nlohmann::json pj = nlohmann::json::array();
  for (std::size_t k = 0; k < c.probes.size(); ++k) {
    const auto& p = c.probes[k];
    pj.push_back({{"name", p.name}, {"x", p.x}, {"z", p.z}, {"dry_samples", rs.probe_dry[k]},
                  {"samples", rs.samples}});
    if (rs.probe_dry[k] > 0)
      log << fmt::format("probe {} at (x, z) = ({}, {}) m was above the water (NaN in probes.csv) "
                         "in {} of {} samples\n",
                         p.name, p.x, p.z, rs.probe_dry[k], rs.samples);
  }
  if (!c.probes.empty()) js["probes"] = pj;
  if (theory)
    js["waves"] = {{"type", theory->name()}, {"height", theory->height()},
                   {"period", theory->period()}, {"wavelength", theory->wavelength()},
                   {"depth", theory->depth()}};
  if (!comm.root()) return;  // (the sums above are the ranks' together)
  if (strips()) write_balance_history(dir, *strips());
  log << fmt::format("status {} after {} steps, t = {:.4f} s, wall {:.2f} s\n", status, step, t, wall);
  log.flush();
  write_file_atomic(dir + "/summary.json", js.dump(2) + "\n");  // last: a summary names only what is there
}

// summary.json while the run is under way: a run that ends without its final summary
// (killed, the machine lost) leaves "running" and its PID, never an earlier run's status
void Simulation::Impl::write_running(const std::string& dir) {
  if (!comm.root()) return;
  nlohmann::json js;
  js["case"] = c.name;
  js["status"] = "running";
  js["pid"] = static_cast<long>(::getpid());
  if (checkpoint_step >= 0)
    js["checkpoint"] = {{"file", "checkpoint/state.bin"}, {"time", checkpoint_t}, {"step", checkpoint_step}};
  write_file_atomic(dir + "/summary.json", js.dump(2) + "\n");
}

// The fields (fields/sph_*.vtu, fnpf_*.vtu) and their ParaView collections
struct Simulation::Impl::Fields {
  std::unique_ptr<io::PvdCollection> sph, fnpf;
  Fields(Impl& m, const std::string& dir, const RunState* resumed) {
    if (m.flume && m.comm.root()) sph = std::make_unique<io::PvdCollection>(dir + "/fields/sph.pvd");
    if (!m.tanks.empty() && m.comm.root()) fnpf = std::make_unique<io::PvdCollection>(dir + "/fields/fnpf.pvd");
    if (resumed && sph) sph->restore(resumed->pvd_sph);
    if (resumed && fnpf) fnpf->restore(resumed->pvd_fnpf);
  }
};

void Simulation::Impl::write_fields(const std::string& dir, Fields& f, RunState& rs, double t) {
  if (flume) write_particles(dir, f.sph.get(), rs.field_index, t);
  if (f.fnpf) write_grids(dir, *f.fnpf, rs.field_index, t);
  ++rs.field_index;
  rs.last_field_t = t;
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

// The next output time: the SPH's (dual) steps land on it (checkpoints do not: one is
// taken at the first step at or after its time, so that checkpoints never change a run).
// An end within eps of an output time lands on that time, so that a run ended there and
// resumed with a raised time.end takes the steps of the longer run.
double Simulation::Impl::next_stop(const RunState& rs, double t_end, double eps) const {
  double t_stop = rs.next_gauge;
  if (c.fields_every > 0) t_stop = std::min(t_stop, rs.next_field);
  return t_stop > t_end + eps ? t_end : t_stop;
}

// Whether a scheduled output (at `next`, every `every` s) is due at t; moves `next` on.
static bool due(double t, double& next, double every, double eps) {
  if (!(every > 0) || t < next - eps) return false;
  while (next <= t + eps) next += every;
  return true;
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

// The fields at the end: the final state, unless the last step's fields were it; after a
// failure the state where it failed (FNPF-only: the last good state), which may be too
// broken to write. A final state whose FNPF does not solve throws (UnstableError).
void Simulation::Impl::last_fields(const std::string& dir, Fields& f, RunState& rs, bool failed,
                                   double t_failed) {
  try {
    if (failed) write_fields(dir, f, rs, t_failed);  // labelled with the time it failed at
    else if (c.fields_every > 0 && rs.t != rs.last_field_t) write_fields(dir, f, rs, rs.t);
  } catch (const std::exception& e) {
    if (!failed) throw;
    log << "could not write the fields of the failed state: " << e.what() << "\n";
  }
}

int Simulation::run(const RunOptions& opt) {
  Impl& m = *impl_;
  const io::Case& c = m.c;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const std::string dir = opt.out_dir.empty() ? "out/" + c.name : opt.out_dir;
  const double t_end = m.flume ? c.t_end : m.derived.steps * m.derived.dt;
  RunState rs;
  if (!m.begin(dir, rs, opt.resume, t_end)) {
    if (m.comm.root())
      std::cerr << fmt::format("hywave: the checkpoint in {} is at t = {:.6g} s, time.end: nothing to run (raise "
                               "time.end with --set time.end=... to go on)\n",
                               dir, rs.t);
    return 0;
  }
  const double eps = rs.eps;
  CsvRecorders csv = m.csv_recorders(dir, rs, opt.resume ? &rs.files : nullptr);
  Impl::Fields fields(m, dir, opt.resume ? &rs : nullptr);
  auto sample = [&](double t) {
    ScopedTimer st(m.t_output);
    ++rs.samples;
    csv.sample(t);
  };
  const double wall0 = wall_now();
  std::string status = "completed", failure;
  std::exception_ptr failure_ptr;
  int stopped_by = 0;
  const auto stop_requested = [&m] {
    return m.comm.size() > 1 ? static_cast<int>(m.comm.max(double(stop_signal()))) : stop_signal();
  };
  if (!opt.resume) {
    try {
      m.start(rs, opt.progress, stop_requested);
    } catch (const SettlingStopped& s) {  // nothing to checkpoint yet: the run starts after it
      m.write_summary(dir, rs, "stopped", "stopped while settling, before t = 0: nothing to resume", s.signal,
                      wall_now() - wall0);
      return s.signal;
    }
    sample(0.0);
    if (c.fields_every > 0) m.write_fields(dir, fields, rs, 0.0);
  }
  const double t0 = rs.t;
  const std::int64_t step0 = rs.step;  // this part of the run starts here
  double last_progress = wall0, last_checkpoint = wall0;
  try {
    while (rs.t < t_end - eps) {
      m.stepper->step(m.next_stop(rs, t_end, eps));
      const double t = rs.t = m.stepper->time();
      ++rs.step;
      if (m.flume) rs.particle_sum += static_cast<double>(m.flume->fluid_count());
      if (due(t, rs.next_gauge, c.gauges_every, eps)) sample(t);
      if (due(t, rs.next_field, c.fields_every, eps)) m.write_fields(dir, fields, rs, t);
      const double now = wall_now();
      const bool by_time = due(t, rs.next_checkpoint, c.checkpoint_every, eps);
      bool by_wall = c.checkpoint_wall > 0 && now - last_checkpoint >= 60.0 * c.checkpoint_wall;
      if (c.checkpoint_wall > 0 && m.comm.size() > 1) by_wall = m.comm.max(by_wall ? 1.0 : 0.0) > 0;  // together
      if ((by_time || by_wall) && t < t_end - eps) {  // (the end writes its own)
        m.try_checkpoint(dir, rs, csv, fields, rs.wall + (now - wall0));
        last_checkpoint = wall_now();
      }
      // every rank stops at the same step (mpirun passes the signal on to each)
      if ((stopped_by = stop_requested()) != 0) {
        status = "stopped";
        break;
      }
      if (now - last_progress > c.progress_every) {
        csv.flush();  // current files for long runs
        const double el = now - wall0;
        if (opt.progress && m.comm.root())
          std::cerr << fmt::format("\r[hywave] t = {:8.3f} / {:.3f} s  {:7.1f} steps/s  ETA {:6.0f} s{} ",
                                   t, t_end, (rs.step - step0) / el, (t_end - t) / ((t - t0) / el),
                                   m.split(rs.wall + el))
                    << std::flush;
        last_progress = now;
      }
    }
    if (status == "completed") m.last_fields(dir, fields, rs, false, rs.t);
    csv.flush();
  } catch (const UnstableError& e) {
    status = "unstable";
    failure = e.what();
    failure_ptr = std::current_exception();
    m.last_fields(dir, fields, rs, true, e.time());
  } catch (const OutputError& e) {  // the outputs after the last checkpoint are not whole
    status = "output_error";
    failure = e.what();
    failure_ptr = std::current_exception();
  }
  if (opt.progress && m.comm.root()) std::cerr << "\n";
  // completed or stopped: a checkpoint to go on from (a raised time.end, or the rest);
  // an unstable state is not one, and the last good checkpoint stays
  const double wall = rs.wall + (wall_now() - wall0);
  rs.end_off_grid = status == "completed" && std::abs(rs.t - (rs.next_gauge - c.gauges_every)) > eps &&
                    !(c.fields_every > 0 && std::abs(rs.t - (rs.next_field - c.fields_every)) <= eps);
  if ((status == "completed" || status == "stopped") && !m.try_checkpoint(dir, rs, csv, fields, wall)) {
    status = "output_error";
    failure = fmt::format("the final checkpoint, {}, could not be written (log.txt gives the reason)",
                          checkpoint_path(dir, m.comm.rank()));
    failure_ptr = std::make_exception_ptr(OutputError(checkpoint_path(dir, m.comm.rank()), "see log.txt"));
  }
  if (status != "output_error" && m.comm.root() && !m.log.good()) {
    status = "output_error";
    failure = "log.txt could not be written";
    failure_ptr = std::make_exception_ptr(OutputError(dir + "/log.txt", os_reason(errno)));
  }
  try {
    m.write_summary(dir, rs, status, failure, stopped_by, wall);
  } catch (const OutputError& e) {
    std::cerr << "hywave: " << e.what() << "\n";
    if (!failure_ptr) throw;  // a run that did not fail otherwise fails here (exit 4)
  }
  if (!failure.empty()) {
    m.log << failure << "\n";
    m.log.flush();
    std::rethrow_exception(failure_ptr);
  }
  return stopped_by;
}

}  // namespace hywave

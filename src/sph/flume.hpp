#pragma once
// An SPH numerical flume: the delta-SPH solver, fixed ghost particles for the bed and
// both end walls, fixed structures, pneumatic chambers, damping zones, the piston wave
// maker, and the gauges. Built from its
// FlumeConfig (app/assemble.cpp fills it from a case); the time loop calls step(); outputs
// read the particles.
#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "sph/chamber.hpp"
#include "core/communicator.hpp"
#include "sph/damping.hpp"
#include "sph/decomposition.hpp"
#include "sph/dissipation.hpp"
#include "sph/gauge.hpp"
#include "sph/ghost_boundary.hpp"
#include "sph/solver.hpp"
#include "sph/structure.hpp"
#include "sph/wave_maker.hpp"

namespace hywave::sph {

// The ends of the SPH domain: walls at sph.x_min / sph.x_max by default; an open end
// (coupling) has no wall, and its water (the open zone included) reaches out to
// the given outer boundary.
struct FlumeEnds {
  std::optional<double> left_outer, right_outer;
};

// What a flume is built from.
struct FlumeConfig {
  SolverConfig solver;                     // c0 resolved; gz = -g; the domain bounds are the flume's
  double x_min = 0.0, x_max = 1.0;         // the SPH domain [m]
  std::vector<std::array<double, 2>> bed;  // bed polyline (x increasing; constant beyond; one point: flat)
  double wave_height = 0.0;                // the incident waves' H (the side walls' height)
  enum class Start { still, standing_wave, water_column };
  Start start = Start::still;
  double standing_amplitude = 0.0, standing_wavelength = 1.0;  // Start::standing_wave
  double column_x_max = 0.0;                                   // Start::water_column
  struct Piston {
    double height = 0.0, period = 1.0, ramp_time = 0.0;
    int order = 2;  // 1: linear, 2: second order (wave_maker.hpp)
  };
  std::optional<Piston> piston;
  std::vector<std::array<double, 2>> damping_zones;  // [x_min, x_max] each
  SurfaceReading surface_reading = SurfaceReading::fraction;
  bool ghost_mls = false;  // GhostSettings::mls
  std::vector<Body> structures;  // fixed bodies in the water (structure.hpp)
  std::vector<ChamberConfig> chambers;  // pneumatic chambers (chamber.hpp)
  // the right-hand side's energy budget over [x_min, x_max] after every step (dissipation.hpp)
  std::optional<std::array<double, 2>> budget_window;
  double bed_z(double x) const;      // the polyline, constant beyond its ends
  double max_depth() const;          // the largest still-water depth over [x_min, x_max]
};

class Flume {
 public:
  explicit Flume(const FlumeConfig& config, const FlumeEnds& ends = {});
  // The solver's hooks hold pointers to this flume's members: neither copied nor moved.
  Flume(const Flume&) = delete;
  Flume& operator=(const Flume&) = delete;
  // Cuts the flume into strips along x, one per rank of comm (sph/decomposition.hpp): this
  // rank keeps its strip's water, its ghosts and its halo. Every rank must have built the
  // same flume. From here every step, and every sum below (mass, momentum, energy, counts),
  // is collective over the ranks; eta_at, probe and surface_feedback read this rank's
  // particles (the owner of x gives the value: decomposition()->owns(x)).
  // balance_every, relaxation, keep_out: DecompositionConfig. exchange_after_step false:
  // the strips exchange when exchange_strips() is called (after the open boundaries have
  // changed the particles: coupling/sph_open.hpp), not at the end of step().
  void distribute(const Communicator& comm, int balance_every, double relaxation,
                  const std::vector<std::array<double, 2>>& keep_out = {}, bool exchange_after_step = true);
  // How far beyond a structure, a chamber, an end wall (distribute keeps the cuts clear of
  // them) or an open end's zones (given in keep_out) the cuts keep: five supports and the
  // lists' skin (decomposition.hpp)
  double keep_out_margin() const {
    return 5.0 * solver_->kernel().support() + solver_->config().skin_over_h * solver_->config().h();
  }
  // Between steps, distributed: migration and halos (StripDecomposition::exchange), then
  // the load balancing with this rank's work since the last exchange (its wall time less
  // its waits: the step, the open boundaries, the outputs). Either way the lists are then built at
  // the particles' positions (one rank: Solver::rebuild_lists), so that the queries after
  // it (the coupling's feedback) sum in the same order on one rank as on several.
  void exchange_strips();
  const StripDecomposition* decomposition() const { return decomp_.get(); }  // nullptr: one rank
  // Advances one SPH step, not past t_stop (Solver::step); returns its dt.
  double step(double t_stop = std::numeric_limits<double>::infinity());
  // Settles the start lattice. A lattice at rest with the hydrostatic density is not an
  // SPH equilibrium near the free surface, where the kernel is cut: the particles there
  // rearrange over the first seconds and leave a seiche (coupled still water: kinetic
  // energy 0.056 J/m at 3 s, +-2e-4 m in the FNPF; docs/validation/coupled_still_water.md). settle() runs the
  // SPH from t = -duration to 0 with all its hooks (walls) and `between_steps` after each
  // step (the open boundaries, whose drive is still before t = 0), relaxes the fluid
  // velocities after each step by exp(-dt / tau) (a damped dynamics that decays toward the
  // nearest equilibrium), then sets them to 0 and the clock to t = 0.
  struct SettleReport {
    long steps = 0;
    double kinetic_peak = 0, kinetic_end = 0;  // [J/m], before the final reset
  };
  SettleReport settle(double duration, double tau,
                      const std::function<void(double dt)>& between_steps = {});
  double time() const { return solver_->time(); }
  Solver& solver() { return *solver_; }
  const Solver& solver() const { return *solver_; }
  const Particles& particles() const { return solver_->particles(); }
  // SPH gauge (NaN where dry), read as sph.surface_reading says (sph/gauge.hpp)
  double eta_at(double x) const;
  bool probe(double x, double z, double& p, double& u, double& w) const;
  // eta^S and the surface velocity (u~^S, w~^S (P32)) at x for the FNPF (sph/gauge.hpp);
  // false where dry
  bool surface_feedback(double x, double& eta, double& u, double& w) const;
  // surface_feedback at each of xs, each from the rank that owns its point (collective when
  // distributed); ok[k] = 0 where dry
  void surface_feedback_at(const std::vector<double>& xs, std::vector<double>& eta, std::vector<double>& u,
                           std::vector<double>& w, std::vector<std::uint8_t>& ok) const;
  double fluid_mass() const;
  // the water's momentum per metre width, sum m u and sum m w [kg m/s per m]
  std::array<double, 2> momentum() const;
  // Energies of the fluid particles per unit width [J/m]: kinetic sum m |u|^2 / 2,
  // potential sum m g z, and compressible (elastic) sum m c0^2 [ln(rho/rho0) + rho0/rho - 1],
  // the work of p = c0^2 (rho - rho0) (Antuono et al. 2015). Without inflow their sum can
  // only fall (viscosity and the delta-term dissipate).
  struct Energy {
    double kinetic = 0, potential = 0, compressible = 0;
    double total() const { return kinetic + potential + compressible; }
  };
  Energy energy() const;
  std::size_t fluid_count() const;
  void detect_free_surface();
  double c0() const { return solver_->config().c0; }
  double z_top() const { return ghosts_->geometry().z_top; }  // top of the side walls
  const FlumeConfig& config() const { return cfg_; }
  std::size_t wall_reflections() const {  // walls' and structures' (collective when distributed)
    return decomp_ ? static_cast<std::size_t>(decomp_->comm().sum(static_cast<std::int64_t>(reflections_)))
                   : reflections_;
  }
  // the structures (nullptr: none) and the force on each, at the particles as they are
  const Structures* structures() const { return structures_.get(); }
  std::vector<BodyForce> structure_forces() const;
  const Chambers* chambers() const { return chambers_.get(); }  // nullptr: none
  // the right-hand side's energy budget (nullptr: FlumeConfig::budget_window not set); its
  // works are summed over the ranks
  const DissipationBudget* budget() const { return budget_.get(); }
  // Checkpoint: the solver's state, the walls' and the safeguard's count
  void serialize(Archive& a) {
    a.section("sph.flume");
    a(*solver_), a(*ghosts_), a(reflections_);
    if (chambers_) a(*chambers_);
    if (decomp_) a(*decomp_);
    if (budget_) a(*budget_);
  }

 private:
  // the constructor's stages (flume.cpp): the walls' geometry, the wave maker, ghosts and
  // structures, the start's water, the boundary particles, the solver's hooks
  WallGeometry wall_geometry(const FlumeEnds& ends, const SolverConfig& cfg, double d, double H,
                             double amp) const;
  void make_walls(const WallGeometry& geo, const SolverConfig& cfg, double d, double g);
  Particles initial_water(const SolverConfig& cfg, double amp) const;
  void add_boundary_particles(Particles& P);
  void connect_hooks();
  double advance(double t_stop);  // the solver's step, and the strips' exchange after it
  double reduced(double v) const { return decomp_ ? decomp_->comm().sum(v) : v; }
  // f(x) from the rank whose strip holds x (collective when distributed; NaN carried)
  double from_owner(double x, const std::function<double(double)>& f) const;
  FlumeConfig cfg_;
  std::unique_ptr<GhostBoundary> ghosts_;
  std::unique_ptr<Structures> structures_;
  std::unique_ptr<Chambers> chambers_;
  std::unique_ptr<Solver> solver_;
  std::vector<DampingZone> damping_;
  std::unique_ptr<PistonWaveMaker> piston_;
  std::unique_ptr<StripDecomposition> decomp_;
  std::unique_ptr<DissipationBudget> budget_;
  bool exchange_after_step_ = true;
  // the load balancing's clock: the wall time and the waits at the end of the last exchange
  double work_from_ = 0.0, waited_from_ = 0.0;
  double z_bottom_ = 0.0;
  SurfaceReading reading_ = SurfaceReading::fraction;
  std::size_t reflections_ = 0;  // particles put back out of the walls (safeguard)
};

}  // namespace hywave::sph

#pragma once
// The SPH model: particles, kernel, neighbour search, the delta-SPH right-hand side and
// its two time-stepping schemes (Scheme below), with hooks for boundary modules.
//
// One step of the dual scheme (Solver::step_dual; docs/theory.md): the lists at r^n, the
// frozen Configuration and the on_configure hooks (ghost stencils) at the step's predicted
// midpoint, N acoustic sub-steps each calling the before_rhs hooks twice, checks, p, the
// after_step hooks once.
//
// One step of the paper scheme (Solver::step_paper):
//   1. if a particle moved more than skin/2 since the last build, or particles were added,
//      removed or reordered: sort the particles by cell (at most every sort_every steps;
//      Particles::permute, on_permute hooks are told), build the cell list (cells support +
//      skin wide) and the neighbour list (radius support + skin); else keep both;
//   2. p from the equation of state (integrated particles), before_rhs hooks (ghosts...),
//      RHS at t^n; dt (fixed, or the adaptive bound below);
//   3. predictor to t + dt/2, p, before_rhs hooks, RHS at t + dt/2;
//   4. corrector and final update; NaN / escape checks; p; after_step hooks.
// Boundary modules plug in as hooks: e.g. for the fixed ghosts
//   solver.before_rhs_shared.push_back([&](Particles& P, const CellList& c, const Kernel& K,
//                                          double t) { ghosts.update_shared(P, c, K); });
// The CellList given to hooks holds every particle; it stays valid for queries within the
// kernel support during the whole step (cells are support + skin wide; paper: no particle
// moves more than skin/2 between builds, checked before every RHS; dual: rebuilt every
// advection step, the skin at least the step's reach). Hooks must not add or
// remove particles; only after_step hooks and edit_particles may (Particles::layout
// changes, and the lists are rebuilt before they return, so that cells() indexes the
// particles as they are).
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "core/timer.hpp"
#include "sph/cell_list.hpp"
#include "sph/configuration.hpp"
#include "sph/fluid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/rhs.hpp"

namespace hywave::sph {

struct Fluid;  // fluid.hpp

// How a step advances the particles:
//   paper: Monaghan's predictor-corrector (P5) at the acoustic dt, every quantity
//          re-evaluated at both stages (two right-hand sides per step);
//   dual:  dual-criteria time stepping (Zhang, Rezavand & Hu 2020): one advection step
//          dt_ad = min(cfl_advection h / max(|u|max, U_ref), 0.25 sqrt(h / |a|max),
//          h / (alpha c0), max_dt)
//          forms the neighbour list and the frozen Configuration once;
//          N = ceil(dt_ad / dt_ac) acoustic sub-steps of dt_ad / N, dt_ac =
//          cfl_acoustic h / (c0 + |u|max) (and the force bound), each a kick-drift-kick
//          leapfrog with one right-hand side (Springel 2005, GADGET-2 §5: the
//          velocity-dependent terms at the predicted u^n + dt a^n).
enum class Scheme { paper, dual };

struct SolverConfig {
  Scheme scheme = Scheme::dual;  // the case file's default (sph.scheme)
  double dx = 0.01;            // initial particle spacing [m]
  double h_over_dx = 1.33;     // smoothing length h = h_over_dx dx
  KernelType kernel = KernelType::gaussian;
  double rho0 = 1000.0;        // [kg/m^3]
  double c0 = 20.0;            // numerical speed of sound [m/s]; docs/design.md §3: 10 sqrt(g (d + H))
  double gx = 0.0, gz = -9.81; // gravity [m/s^2]
  double delta = 0.1;          // delta-SPH coefficient
  double alpha = 0.01;         // artificial viscosity coefficient
  Viscosity viscosity = Viscosity::artificial;  // the viscous term (rhs.hpp)
  double riemann_limiter = 3.0;                 // riemann: eta of beta = min(eta dU, c0)
  double cfl = 0.25;           // paper: dt <= cfl h / (c0 + max|u|)
  double cfl_advection = 0.25; // dual: particles move at most about this times h per
                               // advection step, over which the geometry is frozen
  double cfl_acoustic = 0.6;   // dual: the acoustic sub-step
  double reference_speed = 0;  // dual: U_ref [m/s], a floor of |u|max in dt_ad (SPHinXsys'
                               // U_ref); <= 0: c0 / 10, the speed c0 is chosen for (c0 =
                               // 10 U): about 4 sub-steps per advection step
  double fixed_dt = 0.0;       // > 0: use this dt (dual: the sub-step) instead of the
                               // adaptive one
  double max_dt = std::numeric_limits<double>::infinity();  // cap of a step's dt (dual:
                               // of the advection step), e.g. a coupled FNPF's stable dt
  double skin_over_h = 0.1;    // neighbour-list skin (radius = support + skin); dual
                               // takes at least the advection step's reach (0.3 h)
  double renorm_lambda_min = 0.2;
  int sort_every = 10;         // reorder particles by cell every n steps (memory locality;
                               // particles move < 0.1 h per step); 0: never
  // Domain box: a particle leaving it is an instability (UnstableError).
  double x_min = -std::numeric_limits<double>::infinity();
  double x_max = std::numeric_limits<double>::infinity();
  double z_min = -std::numeric_limits<double>::infinity();
  double z_max = std::numeric_limits<double>::infinity();
  double h() const { return h_over_dx * dx; }
  // the water: rho0, c0 and the magnitude of gravity (the equation of state, sph/fluid.hpp)
  Fluid fluid() const { return Fluid{rho0, c0, std::hypot(gx, gz)}; }
};

// U_ref [m/s] of the dual scheme's advection step: reference_speed, or c0 / 10 (the speed
// c0 is chosen for) where that is not set.
double reference_speed(const SolverConfig& c);

// The skin of the pair lists and cells, in h, that a solver of this configuration uses
// (the dual scheme: at least the reach of an advection step).
double list_skin_over_h(const SolverConfig& c);

struct SolverStats {
  Stopwatch neighbours;   // cell sort, cell list, neighbour list
  Stopwatch rhs;          // right-hand-side evaluations (dual: and forming the configuration)
  Stopwatch integration;  // predictor, corrector, dt, checks, equation of state
  Stopwatch hooks;        // before_rhs and after_step hooks
  std::int64_t steps = 0;
  std::int64_t particle_steps = 0;  // sum over steps of the integrated particles
  std::int64_t neighbour_builds = 0;  // cell + neighbour list builds (only when stale)
  std::int64_t rhs_evaluations = 0;   // right-hand sides (paper: 2 per step)
  std::int64_t substeps = 0;          // dual: acoustic sub-steps (paper: = steps)
  double mean_neighbours = 0.0;     // at the last step (within the kernel support)
};

class Solver {
 public:
  using BeforeRhs = std::function<void(Particles&, const CellList&, const Kernel&, double t)>;
  using AfterStep = std::function<void(Solver&, double dt)>;
  using OnPermute = std::function<void(const std::vector<std::size_t>& perm)>;
  using OnConfigure = std::function<void(const Particles&, const CellList&, const Kernel&)>;
  using Edit = std::function<void(Particles&, const CellList&, const Kernel&)>;

  Solver(const SolverConfig& config, Particles particles = {});

  // Advances one step (dual: one advection step); returns the dt used. Throws
  // UnstableError on NaN or escape. dual: the step does not pass t_stop (the advection
  // steps up to it are made equal), so that outputs fall on their times; paper: ignored.
  double step(double t_stop = std::numeric_limits<double>::infinity());
  // Between steps: a boundary module changes the particles (adds, removes, sets kinds and
  // values: the open ends) with the cell list of the step just taken. Afterwards the
  // survivors keep their derivatives (dual: a stable compaction plus appended particles,
  // matched by id) and the lists index the particles as they are. Timed as a hook.
  void edit_particles(const Edit& f);
  // Between steps: f removes and appends particles together with their derivatives
  // (du, dw, drho kept as long as the particles), as the strip decomposition's migration
  // and halos do (sph/decomposition.hpp); the lists are rebuilt after, once.
  void edit_with_derivatives(const std::function<void(Particles&, Derivatives&)>& f);
  // Between steps: the lists built afresh at the particles' positions now.
  void rebuild_lists();
  double time() const { return t_; }
  void set_time(double t) { t_ = t; }

  Particles& particles() { return P_; }
  const Particles& particles() const { return P_; }
  const SolverConfig& config() const { return cfg_; }
  const Kernel& kernel() const { return K_; }
  const RhsParams& rhs_params() const { return prm_; }
  const CellList& cells() const { return cells_; }
  // Derivatives of the last RHS evaluation (paper: t + dt/2 of the last step; dual: the
  // end of the last sub-step).
  const Derivatives& derivatives() const { return D_; }
  // assign_regions' result at the last pair list (empty: no regions), indexed as the
  // particles are until they are added, removed or reordered
  const std::vector<std::uint16_t>& pair_regions() const { return region_; }
  const SolverStats& stats() const { return stats_; }
  // p = c0^2 (rho - rho0) for the integrated particles (P5)
  void apply_equation_of_state();
  // The dt the adaptive rule gives for the given derivatives (ignores fixed_dt; dual:
  // the acoustic sub-step).
  double adaptive_dt(const Derivatives& D) const;
  // dual: the advection step's dt for the given derivatives (before max_dt).
  double advection_dt(const Derivatives& D) const;
  // Checkpoint: the particles, the time, the carried derivatives and the statistics. On
  // loading, the cell list (and the paper scheme's pair list) is rebuilt at the positions
  // it was built at, so that every later sum runs in the same order.
  void serialize(Archive& a);

  std::vector<BeforeRhs> before_rhs;  // called before every RHS evaluation
  // The same, called by every thread of a parallel region, which share the work (orphaned
  // `omp for`; the dual scheme runs each sub-step in one region): after before_rhs
  std::vector<BeforeRhs> before_rhs_shared;
  std::vector<AfterStep> after_step;  // called at the end of every step
  std::vector<OnPermute> on_permute;  // told when particles are reordered
  // dual: called once per advection step, after the configuration is formed at r^n, for
  // the boundary modules to freeze their own stencils (the ghosts')
  std::vector<OnConfigure> on_configure;
  // Regions of the particles (structure.hpp), set before every pair list is formed (or
  // empty: no regions); pairs of different non-zero regions are left out.
  std::function<void(const Particles&, std::vector<std::uint16_t>&)> assign_regions;
  // The air's load on each particle as an acceleration (chamber.hpp; RhsParams::a_air_x/z),
  // set once per step before its right-hand sides (or empty: none).
  std::function<void(const Particles&, std::vector<double>&, std::vector<double>&)> assign_air_load;
  // Distributed over ranks (sph/decomposition.hpp): the element-wise maximum over all ranks,
  // in place, of |u|max and |a|max (one global dt) and of the checks' failure flags (or
  // empty: one rank).
  std::function<void(double*, int)> reduce_max;

 private:
  double step_paper();
  double step_dual(double t_stop);
  // step_dual's stages (solver.cpp); those after dual_step_sizes are called by every thread
  // of its parallel region and share their loops (orphaned `omp for`)
  void dual_step_sizes(double t_stop, double& dt_ad, double& dt, long& substeps);
  void acoustic_substep(long k, double t0, double dt, double hdt, const Fluid& fluid, bool lead);
  void kick_density_and_drift(double kick, double hdt, const Fluid& fluid);
  void kick_velocity_and_drift(double dt, double hdt);
  void close_density(double hdt, const Fluid& fluid);
  void rebuild_neighbours(bool sort);
  bool neighbours_stale() const;
  void evaluate(double t);
  void evaluate_frozen();
  void run_before_rhs(double t);
  void run_before_rhs_shared(double t);  // by every thread of a region
  void max_speed_and_acceleration(const Derivatives& D, double& u, double& a) const;
  double acoustic_dt(double u_max, double a_max) const;
  double advection_dt(double u_max, double a_max) const;
  void count_step();
  void carry_derivatives();
  template <class F>
  void changing_particles(F&& f);
  void form_configuration(double tau);
  void check(double dt) const;
  SolverConfig cfg_;
  Kernel K_;
  RhsParams prm_;
  Particles P_;
  CellList cells_;
  FastRhs fast_;
  Configuration conf_;  // dual: the frozen geometry of the advection step
  Derivatives D_;
  std::uint64_t D_layout_ = ~std::uint64_t{0};  // P_.layout D_ was evaluated for
  bool lists_fresh_ = false;  // the lists were built at the particles' current positions
  std::vector<std::uint16_t> region_;  // assign_regions' result at the last list
  const std::uint16_t* regions();      // assign_regions' now, or nullptr: none
  std::vector<double> a_air_x_, a_air_z_;  // assign_air_load's for the step
  void set_air_load();
  std::vector<double> scratch_;  // for reordering the derivatives
  std::vector<std::size_t> order_scratch_;    // the cell order applied by a sort
  Particles::PermuteBuffers permute_buffers_;  // the particles' reordering
  std::vector<double> xr_, zr_;  // dual: the positions while forming at the midpoint
  std::vector<std::int64_t> ids_before_hooks_;  // dual: P_.id before the hooks' changes
  std::int64_t next_id_before_hooks_ = 0;
  std::vector<std::int64_t> from_scratch_;
  std::vector<double> xb_, zb_;                   // positions at the neighbour-list build
  std::vector<double> x0_, z0_, u0_, w0_, rho0_;  // state at t^n
  double t_ = 0.0;
  std::uint64_t layout_built_ = ~std::uint64_t{0};  // P_.layout at the last build
  std::int64_t last_sort_step_ = std::numeric_limits<std::int64_t>::min() / 2;
  SolverStats stats_;
};

// Initial state: a rectangular block of fluid on the lattice dx, particle centres at
// x0 + (i + 1/2) dx, z0 + (k + 1/2) dx, filling [x0, x1] x [z0, z1], at rest, with
// the hydrostatic density below the surface eta0 = z1:
//   rho(z) = rho0 exp(g (eta0 - z)/c0^2)
// the exact solution of dp/dz = -rho g with p = c0^2 (rho - rho0) and p(eta0) = 0 (the
// linear profile rho0 (1 + g (eta0 - z)/c0^2) is its first-order truncation and leaves a
// residual O((g d/c0^2)^2) imbalance). Mass m = rho dx^2 (volume dx^2 per particle).
// g: the magnitude of gravity (0 gives a uniform rho0). Returns the index of the first.
std::size_t add_fluid_block(Particles& P, double x0, double x1, double z0, double z1,
                            double dx, double rho0, double c0, double g);

}  // namespace hywave::sph

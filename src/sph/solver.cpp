#include "sph/solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "sph/fluid.hpp"

namespace hywave::sph {

namespace {

RhsParams params_from(const SolverConfig& c) {
  RhsParams p;
  p.rho0 = c.rho0;
  p.c0 = c.c0;
  p.h = c.h();
  p.delta = c.delta;
  p.alpha = c.alpha;
  p.viscosity = c.viscosity;
  p.riemann_limiter = c.riemann_limiter;
  p.gx = c.gx;
  p.gz = c.gz;
  p.renorm_lambda_min = c.renorm_lambda_min;
  return p;
}

SolverConfig with_skin(SolverConfig c) {
  c.skin_over_h = list_skin_over_h(c);
  return c;
}

std::string describe(const Particles& P, std::size_t i) {
  std::ostringstream s;
  s << "particle id " << P.id[i] << " at (x, z) = (" << P.x[i] << ", " << P.z[i]
    << ") m, (u, w) = (" << P.u[i] << ", " << P.w[i] << ") m/s, rho = " << P.rho[i];
  return s.str();
}

}  // namespace

// dual: the neighbour lists are rebuilt once per advection step, in which a particle moves
// at most cfl_advection h + |a| dt_ad^2 / 2 <= (cfl_advection + 1/32) h; the ghosts' node
// lists (cells support + skin wide) must reach that far.
double list_skin_over_h(const SolverConfig& c) {
  return c.scheme == Scheme::dual ? std::max(c.skin_over_h, c.cfl_advection + 0.05) : c.skin_over_h;
}

Solver::Solver(const SolverConfig& config, Particles particles)
    : cfg_(with_skin(config)),
      K_(config.kernel, config.h()),
      prm_(params_from(config)),
      P_(std::move(particles)),
      cells_(K_.support() + cfg_.skin_over_h * config.h()) {
  if (!(cfg_.dx > 0.0) || !(cfg_.h_over_dx > 0.0) || !(cfg_.c0 > 0.0) || !(cfg_.rho0 > 0.0))
    throw std::invalid_argument("sph::Solver: dx, h_over_dx, c0 and rho0 must be > 0");
  if (cfg_.scheme == Scheme::dual &&
      !(cfg_.cfl_advection > 0.0 && cfg_.cfl_advection <= 0.5 && cfg_.cfl_acoustic > 0.0 &&
        cfg_.cfl_acoustic <= 1.0))
    throw std::invalid_argument(
        "sph::Solver: the dual scheme needs 0 < cfl_advection <= 0.5, 0 < cfl_acoustic <= 1");
  if (!(cfg_.max_dt > 0.0)) throw std::invalid_argument("sph::Solver: max_dt must be > 0");
  if (!(cfg_.skin_over_h >= 0.0)) throw std::invalid_argument("sph::Solver: skin must be >= 0");
  rebuild_neighbours(false);  // queries (gauges at t = 0) before the first step
}

void Solver::apply_equation_of_state() {
  const std::size_t n = P_.size();
  const Fluid fluid = cfg_.fluid();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (integrated(P_.kind[i])) P_.p[i] = fluid.pressure(P_.rho[i]);
}

void Solver::serialize(Archive& a) {
  a.section("sph.solver");
  a(P_);
  a(t_);
  a(D_.drho), a(D_.du), a(D_.dw), a(D_.grad_rho_x), a(D_.grad_rho_z), a(D_.lambda);
  a(D_layout_), a(lists_fresh_), a(layout_built_), a(last_sort_step_);
  a(xb_), a(zb_);
  a(stats_.neighbours), a(stats_.rhs), a(stats_.integration), a(stats_.hooks);
  a(stats_.steps), a(stats_.particle_steps), a(stats_.neighbour_builds);
  a(stats_.rhs_evaluations), a(stats_.substeps), a(stats_.mean_neighbours);
  if (!a.loading()) return;
  if (xb_.size() != P_.size() || zb_.size() != P_.size())
    throw ArchiveError("checkpoint: the SPH's list positions do not match its particles");
  // the lists as they were built: the same cells give the same order of every sum
  P_.x.swap(xb_);
  P_.z.swap(zb_);
  cells_.build(P_.x.data(), P_.z.data(), P_.size(), P_.id.data());
  if (cfg_.scheme == Scheme::paper) {
    fast_.build(P_, cells_, cells_.cell(), regions());
  }
  P_.x.swap(xb_);
  P_.z.swap(zb_);
}

void Solver::rebuild_neighbours(bool sort) {
  const std::size_t n = P_.size();
  cells_.build(P_.x.data(), P_.z.data(), n, P_.id.data());
  if (sort) {
    const auto& perm = cells_.order();
    bool identity = true;
    for (std::size_t k = 0; k < n && identity; ++k) identity = perm[k] == k;
    if (!identity) {
      std::vector<std::size_t>& order = order_scratch_;
      order.assign(perm.begin(), perm.end());
      const bool carry =
          cfg_.scheme == Scheme::dual && D_layout_ == P_.layout && D_.du.size() == n;
      P_.permute(order, permute_buffers_);
      if (carry) {  // the derivatives follow their particles (dual: the first kick's)
        for (auto* a : {&D_.du, &D_.dw, &D_.drho}) {
          scratch_.resize(n);
          for (std::size_t k = 0; k < n; ++k) scratch_[k] = (*a)[order[k]];
          a->swap(scratch_);
        }
        D_layout_ = P_.layout;
      }
      for (auto& f : on_permute) f(order);
      cells_.build(P_.x.data(), P_.z.data(), n, P_.id.data());
    }
    last_sort_step_ = stats_.steps;
  }
  if (cfg_.scheme == Scheme::paper) {  // (dual: the Configuration scans the cells itself)
    fast_.build(P_, cells_, cells_.cell(), regions());
  }
  // positions at build: the skin check (paper), and a checkpoint's rebuild (serialize)
  xb_.assign(P_.x.begin(), P_.x.end());
  zb_.assign(P_.z.begin(), P_.z.end());
  layout_built_ = P_.layout;
  lists_fresh_ = true;
  ++stats_.neighbour_builds;
}

// The lists hold all pairs within support + skin at their build: still complete while no
// particle (ghosts moved by hooks, reflected particles included) has moved more than
// skin/2 since, and no particle was added, removed or reordered.
bool Solver::neighbours_stale() const {
  if (P_.layout != layout_built_ || xb_.size() != P_.size()) return true;
  const double half_skin = 0.5 * cfg_.skin_over_h * cfg_.h();
  double moved2 = 0.0;
  const std::size_t n = P_.size();
#pragma omp parallel for schedule(static) reduction(max : moved2)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = P_.x[i] - xb_[i], dz = P_.z[i] - zb_[i];
    moved2 = std::max(moved2, dx * dx + dz * dz);
  }
  return moved2 > half_skin * half_skin;
}

void Solver::evaluate(double t) {
  {
    // first, so that the hooks' queries (ghost nodes) see complete lists too
    ScopedTimer T(stats_.neighbours);
    if (neighbours_stale()) rebuild_neighbours(false);  // no reordering within a step
  }
  {
    ScopedTimer T(stats_.integration);
    apply_equation_of_state();
  }
  run_before_rhs(t);
  ScopedTimer T(stats_.rhs);
  fast_.evaluate(P_, K_, prm_, D_);
  D_layout_ = P_.layout;
  ++stats_.rhs_evaluations;
}

// dual: the hooks removed particles (a stable compaction) and appended new ones (the open
// boundaries, the relaxation zones' surface): the survivors keep their derivatives, the
// new particles start with none (their first half-kick of rho is skipped), so that the
// next advection step needs no extra right-hand side. Any other change of the order: the
// next step evaluates afresh.
void Solver::carry_derivatives() {
  const std::size_t n = P_.size(), n0 = ids_before_hooks_.size();
  if (D_.du.size() != n0) return;
  // old index of each particle, -1 for the new ones (ids from next_id on)
  std::vector<std::int64_t>& from = from_scratch_;
  from.assign(n, -1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (P_.id[i] >= next_id_before_hooks_) continue;
    while (k < n0 && ids_before_hooks_[k] != P_.id[i]) ++k;
    if (k == n0) return;  // not a stable compaction: evaluate afresh
    from[i] = static_cast<std::int64_t>(k++);
  }
  for (auto* a : {&D_.du, &D_.dw, &D_.drho}) {
    scratch_.resize(n);
    for (std::size_t i = 0; i < n; ++i) scratch_[i] = from[i] >= 0 ? (*a)[from[i]] : 0.0;
    a->swap(scratch_);
  }
  D_layout_ = P_.layout;
}

// Forms the Configuration and the boundary modules' stencils (on_configure) at the
// predicted positions r + tau u of the integrated particles (the others where they are),
// then puts the positions back. The cells, built at r, reach them: |tau u| <= cfl_advection
// h / 2 is within the skin.
void Solver::form_configuration(double tau) {
  const std::size_t n = P_.size();
  if (tau > 0.0) {
    xr_.assign(P_.x.begin(), P_.x.end());
    zr_.assign(P_.z.begin(), P_.z.end());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (integrated(P_.kind[i]) || P_.kind[i] == Kind::halo) {  // (a halo copy: as its owner)
        P_.x[i] += tau * P_.u[i];
        P_.z[i] += tau * P_.w[i];
      }
  }
  set_air_load();  // (the particles' order of the configuration)
  {
    ScopedTimer T(stats_.rhs);
    conf_.form(P_, K_, prm_, cells_, regions());
  }
  {
    ScopedTimer T(stats_.hooks);
    for (auto& f : on_configure) f(P_, cells_, K_);
  }
  if (tau > 0.0) {
    P_.x.swap(xr_);
    P_.z.swap(zr_);
  }
}

const std::uint16_t* Solver::regions() {
  if (!assign_regions) return nullptr;
  assign_regions(P_, region_);
  return region_.data();
}

void Solver::set_air_load() {
  if (!assign_air_load) return;
  assign_air_load(P_, a_air_x_, a_air_z_);
  prm_.a_air_x = a_air_x_.data();
  prm_.a_air_z = a_air_z_.data();
}

void Solver::run_before_rhs(double t) {
  ScopedTimer T(stats_.hooks);
  for (auto& f : before_rhs) f(P_, cells_, K_, t);
  if (!before_rhs_shared.empty()) {
#pragma omp parallel
    for (auto& f : before_rhs_shared) f(P_, cells_, K_, t);
  }
}

void Solver::run_before_rhs_shared(double t) {
  if (!before_rhs.empty()) {
#pragma omp single
    for (auto& f : before_rhs) f(P_, cells_, K_, t);
  }
  for (auto& f : before_rhs_shared) f(P_, cells_, K_, t);
}

// dual: the right-hand side with the advection step's frozen geometry
void Solver::evaluate_frozen() {
  {
    ScopedTimer T(stats_.integration);
    apply_equation_of_state();
  }
  run_before_rhs(t_);
  ScopedTimer T(stats_.rhs);
  conf_.evaluate(P_, prm_, D_);
  D_layout_ = P_.layout;
  ++stats_.rhs_evaluations;
}

void Solver::max_speed_and_acceleration(const Derivatives& D, double& u, double& a) const {
  const std::size_t n = P_.size();
  double u2 = 0.0, a2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : u2, a2)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P_.kind[i])) continue;
    u2 = std::max(u2, P_.u[i] * P_.u[i] + P_.w[i] * P_.w[i]);
    a2 = std::max(a2, D.du[i] * D.du[i] + D.dw[i] * D.dw[i]);
  }
  if (reduce_max) {  // the maxima over all ranks: one dt
    double v[2] = {u2, a2};
    reduce_max(v, 2);
    u2 = v[0], a2 = v[1];
  }
  u = std::sqrt(u2);
  a = std::sqrt(a2);
}

double Solver::adaptive_dt(const Derivatives& D) const {
  double u, a;
  max_speed_and_acceleration(D, u, a);
  return acoustic_dt(u, a);
}

double Solver::advection_dt(const Derivatives& D) const {
  double u, a;
  max_speed_and_acceleration(D, u, a);
  return advection_dt(u, a);
}

// u, a: |u|max and |a|max of the integrated particles
double Solver::acoustic_dt(double u, double a) const {
  const double h = cfg_.h();
  const double cfl = cfg_.scheme == Scheme::dual ? cfg_.cfl_acoustic : cfg_.cfl;
  double dt = cfl * h / (cfg_.c0 + u);   // acoustic CFL
  if (a > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / a));  // force bound
  return dt;
}

double reference_speed(const SolverConfig& c) {
  return c.reference_speed > 0.0 ? c.reference_speed : 0.1 * c.c0;
}

double Solver::advection_dt(double u, double a) const {
  const double h = cfg_.h();
  double dt = cfg_.cfl_advection * h / std::max(u, reference_speed(cfg_));
  if (a > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / a));  // force bound
  // viscous bound: the artificial viscosity's nu = alpha h c0 / 8 (2D), dt <= h^2 / (8 nu)
  if (cfg_.alpha > 0.0) dt = std::min(dt, h / (cfg_.alpha * cfg_.c0));
  return dt;
}

void Solver::count_step() {
  std::int64_t count = 0;
  const std::size_t n = P_.size();
  for (std::size_t i = 0; i < n; ++i) count += integrated(P_.kind[i]);
  stats_.particle_steps += count;
  ++stats_.steps;
}

double Solver::step(double t_stop) {
  const double dt = cfg_.scheme == Scheme::dual ? step_dual(t_stop) : step_paper();
  if (!after_step.empty())
    changing_particles([&] {
      for (auto& f : after_step) f(*this, dt);
    });
  return dt;
}

void Solver::edit_particles(const Edit& f) {
  changing_particles([&] { f(P_, cells_, K_); });
}

void Solver::rebuild_lists() {
  ScopedTimer T(stats_.neighbours);
  rebuild_neighbours(false);
}

void Solver::edit_with_derivatives(const std::function<void(Particles&, Derivatives&)>& f) {
  const bool carry = D_layout_ == P_.layout && D_.du.size() == P_.size();
  {
    ScopedTimer T(stats_.hooks);
    f(P_, D_);
  }
  if (carry && D_.du.size() == P_.size() && D_.dw.size() == P_.size() && D_.drho.size() == P_.size())
    D_layout_ = P_.layout;
  ScopedTimer T(stats_.neighbours);
  rebuild_neighbours(false);
}

// f may add or remove particles (Particles::layout changes)
template <class F>
void Solver::changing_particles(F&& f) {
  const std::uint64_t layout = P_.layout;
  if (cfg_.scheme == Scheme::dual) {
    ids_before_hooks_ = P_.id;
    next_id_before_hooks_ = P_.next_id;
  }
  {
    ScopedTimer T(stats_.hooks);
    f();
  }
  if (cfg_.scheme == Scheme::dual && P_.layout != layout && D_layout_ == layout)
    carry_derivatives();
  if (P_.layout != layout_built_) {
    // particles were added or removed: the cell list must index the particles as they are
    // now for the queries between steps (gauges, probes, the coupling's feedback); the next
    // step finds the lists fresh, so this costs no extra rebuild
    ScopedTimer T(stats_.neighbours);
    rebuild_neighbours(false);
  }
}

// Monaghan (1989), J. Comput. Phys. 82:1, predictor-corrector (the variant of DualSPHysics'
// "Verlet-free" PC and Gomez-Gesteira et al. 2012): with phi = (u, rho) and D = dphi/dt,
//   predictor  phi^{n+1/2} = phi^n + dt/2 D(t^n),        r^{n+1/2} = r^n + dt/2 u^n
//   corrector  phi^{n+1/2} = phi^n + dt/2 D(t^{n+1/2}),  r^{n+1/2} = r^n + dt/2 u^{n+1/2}
//   final      phi^{n+1} = 2 phi^{n+1/2} - phi^n  (= phi^n + dt D(t^{n+1/2})),
//              r^{n+1} = r^n + dt u^{n+1/2}
// i.e. the explicit midpoint rule: second order, two RHS evaluations per step.
double Solver::step_paper() {
  {
    // Rebuilt only when stale (about every skin / (2 max|u| dt) steps); particles are
    // reordered by cell at a rebuild at most every sort_every steps.
    ScopedTimer T(stats_.neighbours);
    if (neighbours_stale())
      rebuild_neighbours(cfg_.sort_every > 0 && stats_.steps - last_sort_step_ >= cfg_.sort_every);
  }
  const std::size_t n = P_.size();
  set_air_load();
  evaluate(t_);
  double dt;
  {
    ScopedTimer T(stats_.integration);
    dt = cfg_.fixed_dt > 0.0 ? cfg_.fixed_dt : std::min(adaptive_dt(D_), cfg_.max_dt);
    x0_.assign(P_.x.begin(), P_.x.end());
    z0_.assign(P_.z.begin(), P_.z.end());
    u0_.assign(P_.u.begin(), P_.u.end());
    w0_.assign(P_.w.begin(), P_.w.end());
    rho0_.assign(P_.rho.begin(), P_.rho.end());
    const double hdt = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!integrated(P_.kind[i])) continue;
      P_.x[i] += hdt * P_.u[i];  // predictor
      P_.z[i] += hdt * P_.w[i];
      P_.u[i] += hdt * D_.du[i];
      P_.w[i] += hdt * D_.dw[i];
      P_.rho[i] += hdt * D_.drho[i];
    }
  }
  evaluate(t_ + 0.5 * dt);
  {
    ScopedTimer T(stats_.integration);
    const double hdt = 0.5 * dt;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!integrated(P_.kind[i])) continue;
      const double uh = u0_[i] + hdt * D_.du[i], wh = w0_[i] + hdt * D_.dw[i];  // corrector
      P_.x[i] = x0_[i] + dt * uh;  // final: 2 r^{n+1/2} - r^n
      P_.z[i] = z0_[i] + dt * wh;
      P_.u[i] = u0_[i] + dt * D_.du[i];
      P_.w[i] = w0_[i] + dt * D_.dw[i];
      P_.rho[i] = rho0_[i] + dt * D_.drho[i];
    }
    t_ += dt;
    check(dt);
    apply_equation_of_state();
  }
  lists_fresh_ = false;
  count_step();
  ++stats_.substeps;
  stats_.mean_neighbours = fast_.mean_neighbours();
  return dt;
}

// Dual-criteria time stepping. One advection step:
//   1. the cell list at r^n (every advection step: the particles move up to about
//      cfl_advection h in one); the frozen Configuration at the predicted midpoint;
//   2. dt_ad and dt_ac from |u|max and |a|max (SolverConfig), N sub-steps of dt_ad / N;
//   3. per sub-step, the Stormer-Verlet leapfrog of the acoustic pair (rho, u) (as in
//      SPHinXsys' two half-steps), with one right-hand side split in two passes:
//        rho^{k+1/2} = rho^k + dt/2 D^k,    r^{k+1/2} = r^k + dt/2 u^k,   p from (P5)
//        before_rhs hooks (ghosts); momentum(): a at rho^{k+1/2} (viscosity at u^k)
//        u^{k+1}     = u^k + dt a,          r^{k+1} = r^{k+1/2} + dt/2 u^{k+1}
//        before_rhs hooks; continuity(): D^{k+1} at u^{k+1}, rho^{k+1/2}
//        rho^{k+1}   = rho^{k+1/2} + dt/2 D^{k+1}
//      (between sub-steps the two half-kicks of rho are one, rho^{k+3/2} = rho^{k+1/2} +
//      dt D^{k+1}, in the loop that also applies (P5): fewer parallel regions);
//      For the linear acoustic system this is symplectic (stable to omega dt < 2); the
//      predictor-corrector's midpoint rule is not. D^0: the last sub-step's (it follows
//      a reordering), or evaluated afresh when particles were added or removed;
//   4. checks, p, then the after_step hooks (in step()) once, with dt_ad.
double Solver::step_dual(double t_stop) {
  {
    ScopedTimer T(stats_.neighbours);
    const bool sort = cfg_.sort_every > 0 && stats_.steps - last_sort_step_ >= cfg_.sort_every;
    if (!lists_fresh_ || sort || P_.layout != layout_built_) rebuild_neighbours(sort);
  }
  const std::size_t n = P_.size();
  if (D_layout_ != P_.layout || D_.du.size() != n) {
    // no derivatives to start from (the first step, or particles added or removed that
    // could not be matched): the right-hand side at r^n, for a^n, D^n and dt
    form_configuration(0.0);
    evaluate_frozen();
  }
  double dt_ad, dt;
  long substeps;
  dual_step_sizes(t_stop, dt_ad, dt, substeps);
  // the geometry frozen at the advection step's midpoint, r^n + dt_ad/2 u^n
  form_configuration(0.5 * dt_ad);
  lists_fresh_ = false;
  const double t0 = t_;
  const double hdt = 0.5 * dt;
  const Fluid fluid = cfg_.fluid();
  D_.resize(n);
  // One parallel region for all the sub-steps: the threads share each loop (orphaned
  // `omp for`, whose barriers order the phases); the thread 0 keeps the timers.
#pragma omp parallel
  {
    const bool lead = omp_get_thread_num() == 0;
    for (long k = 0; k < substeps; ++k) acoustic_substep(k, t0, dt, hdt, fluid, lead);
    if (lead) stats_.integration.start();
    close_density(hdt, fluid);
    if (lead) stats_.integration.stop();
  }
  D_layout_ = P_.layout;
  stats_.rhs_evaluations += substeps;
  stats_.substeps += substeps;
  {
    ScopedTimer T(stats_.integration);
    t_ = t0 + dt_ad;
    check(dt);
  }
  count_step();
  stats_.mean_neighbours = conf_.mean_neighbours();
  return dt_ad;
}

// Step 2 of step_dual: dt_ad from |u|max and |a|max (up to t_stop), its sub-steps and their dt
void Solver::dual_step_sizes(double t_stop, double& dt_ad, double& dt, long& substeps) {
  ScopedTimer T(stats_.integration);
  double u_max, a_max;  // one reduction for both criteria
  max_speed_and_acceleration(D_, u_max, a_max);
  const double dt_ac = acoustic_dt(u_max, a_max);
  dt_ad = std::min(advection_dt(u_max, a_max), cfg_.max_dt);
  if (!std::isfinite(dt_ad)) dt_ad = dt_ac;  // nothing moves: one sub-step
  const double left = t_stop - t_;
  if (std::isfinite(left) && left > 1e-9 * dt_ad)
    dt_ad = left / std::ceil(left / dt_ad * (1.0 - 1e-12));
  if (cfg_.fixed_dt > 0.0) {
    substeps = std::max(1L, static_cast<long>(std::floor(dt_ad / cfg_.fixed_dt + 1e-9)));
    dt = cfg_.fixed_dt;
    dt_ad = substeps * dt;
  } else {
    substeps = std::max(1L, static_cast<long>(std::ceil(dt_ad / dt_ac - 1e-9)));
    dt = dt_ad / substeps;
  }
}

// Step 3 of step_dual: sub-step k of the leapfrog, by every thread of its region (lead: the timers)
void Solver::acoustic_substep(long k, double t0, double dt, double hdt, const Fluid& fluid,
                              bool lead) {
  if (lead) stats_.integration.start();
  // rho^{k+1/2}: from rho^k by a half step on the first sub-step, from rho^{k-1/2} by
  // a whole one after (the previous sub-step's closing half-kick merged with this one's)
  kick_density_and_drift(k == 0 ? hdt : dt, hdt, fluid);
  if (lead) stats_.integration.stop(), stats_.hooks.start();
  run_before_rhs_shared(t0 + (k + 0.5) * dt);
  if (lead) stats_.hooks.stop(), stats_.rhs.start();
  conf_.momentum_shared(P_, prm_, D_);
  if (lead) stats_.rhs.stop(), stats_.integration.start();
  kick_velocity_and_drift(dt, hdt);
  if (lead) stats_.integration.stop(), stats_.hooks.start();
  run_before_rhs_shared(t0 + (k + 1) * dt);
  if (lead) stats_.hooks.stop(), stats_.rhs.start();
  conf_.continuity_shared(P_, prm_, D_);
  if (lead) stats_.rhs.stop();
}

// rho^{k+1/2} = rho + kick D, p from (P5), r^{k+1/2} = r^k + dt/2 u^k (an orphaned omp for)
void Solver::kick_density_and_drift(double kick, double hdt, const Fluid& fluid) {
  const std::size_t n = P_.size();
  double* __restrict x = P_.x.data();
  double* __restrict z = P_.z.data();
  const double* __restrict u = P_.u.data();
  const double* __restrict w = P_.w.data();
  double* __restrict rho = P_.rho.data();
  double* __restrict p = P_.p.data();
  const double* __restrict drho = D_.drho.data();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P_.kind[i])) continue;
    rho[i] += kick * drho[i];
    p[i] = fluid.pressure(rho[i]);
    x[i] += hdt * u[i];
    z[i] += hdt * w[i];
  }
}

// u^{k+1} = u^k + dt a, r^{k+1} = r^{k+1/2} + dt/2 u^{k+1} (an orphaned omp for)
void Solver::kick_velocity_and_drift(double dt, double hdt) {
  const std::size_t n = P_.size();
  double* __restrict x = P_.x.data();
  double* __restrict z = P_.z.data();
  double* __restrict u = P_.u.data();
  double* __restrict w = P_.w.data();
  const double* __restrict du = D_.du.data();
  const double* __restrict dw = D_.dw.data();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P_.kind[i])) continue;
    u[i] += dt * du[i];  // u^{k+1}
    w[i] += dt * dw[i];
    x[i] += hdt * u[i];
    z[i] += hdt * w[i];
  }
}

// rho^N = rho^{N-1/2} + dt/2 D^N (the closing half-kick) and p (an orphaned omp for)
void Solver::close_density(double hdt, const Fluid& fluid) {
  const std::size_t n = P_.size();
  double* __restrict rho = P_.rho.data();
  double* __restrict p = P_.p.data();
  const double* __restrict drho = D_.drho.data();
#pragma omp for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (integrated(P_.kind[i])) {
      rho[i] += hdt * drho[i];  // rho^N, the last sub-step's closing half-kick
      p[i] = fluid.pressure(rho[i]);
    }
}

void Solver::check(double dt) const {
  const std::size_t n = P_.size();
  std::size_t bad = n, out = n;
#pragma omp parallel for schedule(static) reduction(min : bad, out)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P_.kind[i])) continue;
    const double v = P_.x[i] + P_.z[i] + P_.u[i] + P_.w[i] + P_.rho[i];
    if (!std::isfinite(v) || !(P_.rho[i] > 0.0)) bad = std::min(bad, i);
    if (!(P_.x[i] >= cfg_.x_min && P_.x[i] <= cfg_.x_max && P_.z[i] >= cfg_.z_min &&
          P_.z[i] <= cfg_.z_max))
      out = std::min(out, i);
  }
  if (reduce_max) {  // every rank stops at the same step
    double v[2] = {bad < n ? 1.0 : 0.0, out < n ? 1.0 : 0.0};
    reduce_max(v, 2);
    if ((v[0] > 0 || v[1] > 0) && bad == n && out == n)
      throw UnstableError("SPH: another rank's particles became unstable", t_, "(see rank 0's report)",
                          "reduce sph.cfl or the fixed dt, or check the boundaries");
  }
  if (bad == n && out == n) return;
  std::ostringstream dts;
  dts << " (dt = " << dt << " s)";
  if (bad < n)
    throw UnstableError("SPH: non-finite or non-positive density/velocity/position" + dts.str(),
                        t_, describe(P_, bad),
                        "reduce sph.cfl or the fixed dt, raise c0 (>= 10 x the largest flow "
                        "speed), or check the boundaries around that point");
  if (out < n)
    throw UnstableError("SPH: a particle left the domain box" + dts.str(), t_, describe(P_, out),
                        "check the walls/ghost layers there (leak), or enlarge the domain box; "
                        "a blow-up often starts this way: reduce the cfl");
}

std::size_t add_fluid_block(Particles& P, double x0, double x1, double z0, double z1, double dx,
                            double rho0, double c0, double g) {
  const std::size_t first = P.size();
  const Fluid fluid{rho0, c0, g};
  const long nx = std::lround(std::floor((x1 - x0) / dx + 1e-9));
  const long nz = std::lround(std::floor((z1 - z0) / dx + 1e-9));
  P.reserve(first + static_cast<std::size_t>(std::max(0L, nx) * std::max(0L, nz)));
  for (long k = 0; k < nz; ++k) {
    const double z = z0 + (k + 0.5) * dx;
    const double rho = fluid.hydrostatic_density(z1 - z);
    for (long i = 0; i < nx; ++i)
      P.add(x0 + (i + 0.5) * dx, z, 0.0, 0.0, rho, rho * dx * dx, Kind::fluid);
  }
  for (std::size_t i = first; i < P.size(); ++i) P.p[i] = fluid.pressure(P.rho[i]);
  return first;
}

}  // namespace hywave::sph

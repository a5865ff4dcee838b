#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace hywave::sph {

namespace {

RhsParams params_from(const SolverConfig& c) {
  RhsParams p;
  p.rho0 = c.rho0;
  p.c0 = c.c0;
  p.h = c.h();
  p.delta = c.delta;
  p.alpha = c.alpha;
  p.gx = c.gx;
  p.gz = c.gz;
  p.renorm_lambda_min = c.renorm_lambda_min;
  return p;
}

std::string describe(const Particles& P, std::size_t i) {
  std::ostringstream s;
  s << "particle id " << P.id[i] << " at (x, z) = (" << P.x[i] << ", " << P.z[i]
    << ") m, (u, w) = (" << P.u[i] << ", " << P.w[i] << ") m/s, rho = " << P.rho[i];
  return s.str();
}

}  // namespace

Solver::Solver(const SolverConfig& config, Particles particles)
    : cfg_(config),
      K_(config.kernel, config.h()),
      prm_(params_from(config)),
      P_(std::move(particles)),
      cells_(K_.support() + config.skin_over_h * config.h()) {
  if (!(cfg_.dx > 0.0) || !(cfg_.h_over_dx > 0.0) || !(cfg_.c0 > 0.0) || !(cfg_.rho0 > 0.0))
    throw std::invalid_argument("sph::Solver: dx, h_over_dx, c0 and rho0 must be > 0");
  if (!(cfg_.skin_over_h >= 0.0)) throw std::invalid_argument("sph::Solver: skin must be >= 0");
  rebuild_neighbours(false);  // queries (gauges at t = 0) before the first step
}

void Solver::apply_equation_of_state() {
  const std::size_t n = P_.size();
  const double c2 = cfg_.c0 * cfg_.c0, rho0 = cfg_.rho0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (integrated(P_.kind[i])) P_.p[i] = c2 * (P_.rho[i] - rho0);  // (P5)
}

void Solver::rebuild_neighbours(bool sort) {
  const std::size_t n = P_.size();
  cells_.build(P_.x.data(), P_.z.data(), n);
  if (sort) {
    const auto& perm = cells_.order();
    bool identity = true;
    for (std::size_t k = 0; k < n && identity; ++k) identity = perm[k] == k;
    if (!identity) {
      const std::vector<std::size_t> order = perm;
      P_.permute(order);
      for (auto& f : on_permute) f(order);
      cells_.build(P_.x.data(), P_.z.data(), n);
    }
    last_sort_step_ = stats_.steps;
  }
  fast_.build(P_, cells_, cells_.cell());
  xb_.assign(P_.x.begin(), P_.x.end());  // positions at build, for the skin check
  zb_.assign(P_.z.begin(), P_.z.end());
  layout_built_ = P_.layout;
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
  {
    ScopedTimer T(stats_.hooks);
    for (auto& f : before_rhs) f(P_, cells_, K_, t);
  }
  ScopedTimer T(stats_.rhs);
  fast_.evaluate(P_, K_, prm_, D_);
}

double Solver::adaptive_dt(const Derivatives& D) const {
  const std::size_t n = P_.size();
  double u2 = 0.0, a2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : u2, a2)
  for (std::size_t i = 0; i < n; ++i) {
    if (!integrated(P_.kind[i])) continue;
    u2 = std::max(u2, P_.u[i] * P_.u[i] + P_.w[i] * P_.w[i]);
    a2 = std::max(a2, D.du[i] * D.du[i] + D.dw[i] * D.dw[i]);
  }
  const double h = cfg_.h();
  double dt = cfg_.cfl * h / (cfg_.c0 + std::sqrt(u2));   // acoustic CFL
  if (a2 > 0.0) dt = std::min(dt, 0.25 * std::sqrt(h / std::sqrt(a2)));  // force bound
  return dt;
}

// Monaghan (1989), J. Comput. Phys. 82:1, predictor-corrector (the variant of DualSPHysics'
// "Verlet-free" PC and Gomez-Gesteira et al. 2012): with phi = (u, rho) and D = dphi/dt,
//   predictor  phi^{n+1/2} = phi^n + dt/2 D(t^n),        r^{n+1/2} = r^n + dt/2 u^n
//   corrector  phi^{n+1/2} = phi^n + dt/2 D(t^{n+1/2}),  r^{n+1/2} = r^n + dt/2 u^{n+1/2}
//   final      phi^{n+1} = 2 phi^{n+1/2} - phi^n  (= phi^n + dt D(t^{n+1/2})),
//              r^{n+1} = r^n + dt u^{n+1/2}
// i.e. the explicit midpoint rule: second order, two RHS evaluations per step.
double Solver::step() {
  {
    // Rebuilt only when stale (about every skin / (2 max|u| dt) steps); particles are
    // reordered by cell at a rebuild at most every sort_every steps.
    ScopedTimer T(stats_.neighbours);
    if (neighbours_stale())
      rebuild_neighbours(cfg_.sort_every > 0 && stats_.steps - last_sort_step_ >= cfg_.sort_every);
  }
  const std::size_t n = P_.size();
  evaluate(t_);
  double dt;
  {
    ScopedTimer T(stats_.integration);
    dt = cfg_.fixed_dt > 0.0 ? cfg_.fixed_dt : adaptive_dt(D_);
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
  std::int64_t count = 0;
  for (std::size_t i = 0; i < n; ++i) count += integrated(P_.kind[i]);
  stats_.particle_steps += count;
  ++stats_.steps;
  stats_.mean_neighbours = fast_.mean_neighbours();
  {
    ScopedTimer T(stats_.hooks);
    for (auto& f : after_step) f(*this, dt);
  }
  if (P_.layout != layout_built_) {
    // a hook added or removed particles: the cell list must index the particles as they are
    // now for the queries between steps (gauges, probes, the coupling's feedback); the next
    // step finds the lists fresh, so this costs no extra rebuild
    ScopedTimer T(stats_.neighbours);
    rebuild_neighbours(false);
  }
  return dt;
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
  const long nx = std::lround(std::floor((x1 - x0) / dx + 1e-9));
  const long nz = std::lround(std::floor((z1 - z0) / dx + 1e-9));
  P.reserve(first + static_cast<std::size_t>(std::max(0L, nx) * std::max(0L, nz)));
  for (long k = 0; k < nz; ++k) {
    const double z = z0 + (k + 0.5) * dx;
    const double rho = rho0 * std::exp(g * (z1 - z) / (c0 * c0));  // exact hydrostatic
    for (long i = 0; i < nx; ++i)
      P.add(x0 + (i + 0.5) * dx, z, 0.0, 0.0, rho, rho * dx * dx, Kind::fluid);
  }
  for (std::size_t i = first; i < P.size(); ++i) P.p[i] = c0 * c0 * (P.rho[i] - rho0);
  return first;
}

}  // namespace hywave::sph

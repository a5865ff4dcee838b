#include "sph/flume.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "sph/free_surface.hpp"
#include "sph/gauge.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::sph {

Flume::Flume(const io::Case& c, const FlumeEnds& ends) : c_(c) {
  const io::SphSettings& s = c.sph;
  const double d = c.max_depth(s.x_min, s.x_max);
  double H = 0.0;
  std::unique_ptr<waves::WaveTheory> theory;
  if (c.waves) {
    theory = waves::make_wave_theory(*c.waves, d, c.gravity);
    H = theory->height();
  }
  SolverConfig cfg;
  cfg.dx = s.dx;
  cfg.h_over_dx = s.h_over_dx;
  cfg.kernel = Kernel::parse(s.kernel);
  cfg.rho0 = c.rho0;
  cfg.c0 = s.c0 ? *s.c0 : 10.0 * std::sqrt(c.gravity * (d + H));  // DESIGN §3
  cfg.gz = -c.gravity;
  cfg.delta = s.delta;
  cfg.alpha = s.alpha;
  cfg.cfl = c.cfl;
  cfg.scheme = s.scheme == "paper" ? Scheme::paper : Scheme::dual;
  cfg.cfl_advection = s.cfl_advection;
  cfg.cfl_acoustic = s.cfl_acoustic;
  if (s.reference_speed) cfg.reference_speed = *s.reference_speed;
  if (c.dt) cfg.fixed_dt = *c.dt;
  // Geometry: the case's bed over the SPH domain, walls at the ends that are not open.
  WallGeometry geo;
  geo.wall_left = !ends.left_outer;
  geo.wall_right = !ends.right_outer;
  geo.x_left = ends.left_outer.value_or(s.x_min);
  geo.x_right = ends.right_outer.value_or(s.x_max);
  geo.bed.push_back({geo.x_left, c.bed(geo.x_left)});
  if (c.bathymetry)
    for (const auto& p : c.bathymetry->points)
      if (p[0] > geo.x_left && p[0] < geo.x_right) geo.bed.push_back(p);
  geo.bed.push_back({geo.x_right, c.bed(geo.x_right)});
  z_bottom_ = -d;
  reading_ = parse_surface_reading(s.surface_reading);
  const double amp = c.initial == "standing_wave" ? c.standing_amplitude : 0.0;
  geo.z_top = std::max({0.5 * d, 3.0 * H, 3.0 * amp}) + 4.0 * s.h_over_dx * s.dx;
  // dam break: a square tank (walls as high as the tank is long); the surge runs up the far wall
  if (c.initial == "water_column") geo.z_top = (s.x_max - s.x_min) - d;
  // the wave maker's stroke moves the left wall: keep it clear of the ghosts' reach
  if (s.wave_maker) {
    if (!theory)
      throw InputError("sph.wave_maker", "a wave maker needs a waves: section (height, period)");
    piston_ = std::make_unique<PistonWaveMaker>(theory->height(), theory->period(), d, c.gravity,
                                                s.wave_maker_order, c.ramp_time);
  }
  GhostSettings gs;
  if (piston_) {
    // the paddle's largest retraction behind x_left (sampled over a period, plus a layer)
    double back = 0.0;
    const double T = theory->period(), t0 = c.ramp_time + T;
    for (int k = 0; k < 200; ++k) back = std::max(back, -piston_->displacement(t0 + k * T / 200));
    gs.left_wall_travel = back + s.dx;
  }
  gs.dx = s.dx;
  Kernel K(cfg.kernel, cfg.h());
  gs.support = K.support();
  gs.rho0 = c.rho0;
  gs.c0 = cfg.c0;
  gs.gz = -c.gravity;
  gs.mls = s.ghost_interpolation == "mls";
  gs.x_origin = s.x_min;
  gs.z_origin = -d;
  ghosts_ = std::make_unique<GhostBoundary>(geo, gs);
  // Fluid: the lattice below the initial surface, hydrostatic density (exact for the
  // equation of state, as sph::add_fluid_block).
  Particles P;
  auto surface = [&](double x) {
    if (c.initial == "standing_wave")
      return c.standing_amplitude * std::cos(2 * M_PI * x / c.standing_wavelength);
    return 0.0;
  };
  const double top = amp;
  for (const auto& q : ghosts_->fluid_lattice(top)) {
    const double eta = surface(q[0]);
    if (q[1] > eta) continue;
    if (c.initial == "water_column" && q[0] > c.column_x_max) continue;
    const double rho = c.rho0 * std::exp(c.gravity * (eta - q[1]) / (cfg.c0 * cfg.c0));
    P.add(q[0], q[1], 0.0, 0.0, rho, rho * s.dx * s.dx, Kind::fluid);
  }
  ghosts_->create(P);
  for (std::size_t i = 0; i < P.size(); ++i) P.p[i] = cfg.c0 * cfg.c0 * (P.rho[i] - c.rho0);
  const double margin = 2.0 * d + 1.0;
  cfg.x_min = s.x_min - margin;
  cfg.x_max = s.x_max + margin;
  cfg.z_min = -d - margin;
  cfg.z_max = geo.z_top + margin;
  solver_ = std::make_unique<Solver>(cfg, std::move(P));
  GhostBoundary* gh = ghosts_.get();
  solver_->before_rhs.push_back(
      [gh](Particles& Pp, const CellList& cells, const Kernel& Kk, double) { gh->update(Pp, cells, Kk); });
  solver_->on_configure.push_back(
      [gh](const Particles& Pp, const CellList& cells, const Kernel& Kk) { gh->freeze(Pp, cells, Kk); });
  for (const auto& z : s.damping_zones) {
    DampingZone dz;
    dz.x_min = z[0];
    dz.x_max = z[1];
    dz.interior_at_max = (z[0] - s.x_min) <= (s.x_max - z[1]);
    damping_.push_back(dz);
  }
  std::vector<DampingZone>* dmp = &damping_;
  PistonWaveMaker* pis = piston_.get();
  std::size_t* refl = &reflections_;
  solver_->after_step.push_back([dmp, pis, gh, refl](Solver& sv, double dt) {
    for (const auto& z : *dmp) z.apply(sv.particles(), dt);
    if (pis) {
      const double t = sv.time();
      gh->move_left_wall(sv.particles(), pis->displacement(t), pis->velocity(t), pis->acceleration(t));
    }
    *refl += gh->reflect_penetrating(sv.particles());
  });
}

double Flume::step(double t_stop) { return solver_->step(t_stop); }

Flume::SettleReport Flume::settle(double duration, double tau) {
  if (!(duration > 0) || !(tau > 0)) throw std::invalid_argument("Flume::settle: duration, tau > 0");
  SettleReport r;
  Solver& s = *solver_;
  s.set_time(s.time() - duration);
  const double eps = 1e-9 * (1.0 + duration);
  while (s.time() < -eps) {
    const double dt = s.step();
    const double f = std::exp(-dt / tau);
    Particles& P = s.particles();
    double kinetic = 0.0;  // energy().kinetic, in the same pass
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] == Kind::fluid) P.u[i] *= f, P.w[i] *= f;
      if (is_water(P.kind[i])) kinetic += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.w[i] * P.w[i]);
    }
    ++r.steps;
    r.kinetic_end = kinetic;
    r.kinetic_peak = std::max(r.kinetic_peak, kinetic);
  }
  Particles& P = s.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (is_water(P.kind[i])) P.u[i] = P.w[i] = 0.0;
  s.set_time(0.0);
  return r;
}

double Flume::eta_at(double x) const {
  if (reading_ == SurfaceReading::fraction)
    return surface_elevation(solver_->particles(), solver_->cells(), solver_->kernel(), x,
                             c_.sph.dx, z_bottom_);
  // the water spans the walls (the paddle where it has moved) or an open zone's outer edge
  const WallGeometry& geo = ghosts_->geometry();
  const double x_left = geo.x_left + (piston_ ? piston_->displacement(time()) : 0.0);
  return column_surface(solver_->particles(), solver_->cells(), x, solver_->config().h(),
                        geo.bed_z(x), x_left, geo.x_right);
}

bool Flume::probe(double x, double z, double& p, double& u, double& w) const {
  return sample_point(solver_->particles(), solver_->cells(), solver_->kernel(), x, z, p, u, w);
}

bool Flume::surface_feedback(double x, double& eta, double& u, double& w) const {
  eta = eta_at(x);
  if (!std::isfinite(eta)) return false;
  return surface_velocity(solver_->particles(), solver_->cells(), solver_->kernel(), x, eta, u, w);
}

double Flume::fluid_mass() const {
  const Particles& P = solver_->particles();
  double m = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (is_water(P.kind[i])) m += P.m[i];
  return m;
}

Flume::Energy Flume::energy() const {
  const Particles& P = solver_->particles();
  const double rho0 = c_.rho0, c2 = solver_->config().c0 * solver_->config().c0, g = c_.gravity;
  Energy e;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!is_water(P.kind[i])) continue;
    e.kinetic += 0.5 * P.m[i] * (P.u[i] * P.u[i] + P.w[i] * P.w[i]);
    e.potential += P.m[i] * g * P.z[i];
    const double r = P.rho[i] / rho0;
    e.compressible += P.m[i] * c2 * (std::log(r) + 1.0 / r - 1.0);
  }
  return e;
}

std::size_t Flume::fluid_count() const {
  const Particles& P = solver_->particles();
  return static_cast<std::size_t>(std::count_if(P.kind.begin(), P.kind.end(), is_water));
}

void Flume::detect_free_surface() {
  sph::detect_free_surface(solver_->particles(), solver_->cells(), solver_->kernel());
}

}  // namespace hywave::sph

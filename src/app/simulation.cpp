#include "app/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <optional>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/assemble.hpp"
#include "app/checkpoint.hpp"
#include "app/recorders.hpp"
#include "app/stepper.hpp"
#include "app/stop_signal.hpp"
#include "core/archive.hpp"
#include "core/error.hpp"
#include "core/timer.hpp"
#include "io/vtk.hpp"
#include "coupling/far_field.hpp"
#include "io/case_checks.hpp"
#include "coupling/sph_open.hpp"
#include "coupling/two_way.hpp"
#include "sph/flume.hpp"
#include "waves/ramp.hpp"

namespace hywave {

namespace fs = std::filesystem;

namespace {

using waves::ramp;

// Cost model of one FNPF time step, from `make bench` on the development machine
// (docs/performance.md): seconds per node per step, by stencil order.
double fnpf_seconds_per_node_step(int order) { return (0.2 + 0.075 * (order + 1)) * 1e-6; }

}  // namespace

std::vector<std::string> Derived::lines() const {
  std::vector<std::string> s;
  if (period > 0) {
    s.push_back(fmt::format("wave period        T   = {:.4f} s", period));
    s.push_back(fmt::format("wave length        L   = {:.4f} m", wavelength));
    s.push_back(fmt::format("relative depth     kh  = {:.4f}", kh));
    s.push_back(fmt::format("steepness          H/L = {:.4f}", steepness));
    for (std::size_t d = 0; d < points_per_wavelength.size(); ++d)
      s.push_back(fmt::format("FNPF domain {}: points per wavelength L/dx = {:.1f}", d,
                              points_per_wavelength[d]));
  }
  if (particles > 0) {
    s.push_back(fmt::format("SPH particles          ~ {} (fluid, still water)", particles));
    s.push_back(fmt::format("SPH sound speed    c0  = {:.3f} m/s", c0));
    s.push_back(fmt::format("SPH smoothing      h   = {:.5g} m", h));
    if (height_over_dx > 0) s.push_back(fmt::format("SPH resolution     H/dx = {:.1f}", height_over_dx));
    if (sph_dt_advection > 0)
      s.push_back(fmt::format("SPH time step      dt ~ {:.3g} s (advection step, cfl_advection h / U_ref; "
                              "{} sub-steps of {:.3g} s; adaptive)",
                              sph_dt_advection, std::lround(sph_dt_advection / sph_dt), sph_dt));
    else
      s.push_back(fmt::format("SPH time step      dt ~ {:.3g} s (CFL h / c0; adaptive when dt: auto)", sph_dt));
    if (settle_time > 0)
      s.push_back(fmt::format("SPH settling           {:.4g} s before t = 0 (sph.settle_time)", settle_time));
    if (return_current > 0)
      s.push_back(fmt::format("return current     U_r ~ {:.3g} m/s (g H^2 / (8 c d); mean over {:.3g} s)",
                              return_current, return_window));
  }
  s.push_back(fmt::format("time step          dt  = {:.6g} s", dt));
  s.push_back(fmt::format("steps                  = {}", steps));
  s.push_back(fmt::format("FNPF nodes             = {}", fnpf_nodes));
  s.push_back(fmt::format("estimated run time     ~ {:.0f} s ({})", estimated_seconds,
                          particles > 0 ? "two threads" : "one thread"));
  s.push_back(fmt::format("estimated memory       ~ {:.0f} MB", estimated_bytes / 1e6));
  return s;
}

void check_limits(const Derived& d, const RunLimits& limits) {
  double memory = limits.memory_bytes;
  if (!(memory > 0)) {
    const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGE_SIZE);
    memory = pages > 0 && size > 0 ? 0.8 * static_cast<double>(pages) * static_cast<double>(size) : 1e18;
  }
  std::vector<Diagnostic> over;
  auto limit = [&](double value, double max, const char* what, const char* option, double unit,
                   const char* unit_name) {
    if (value > max)
      over.push_back({"", 0, 0, option,
                      fmt::format("the case needs {:.4g}{} {}, above the limit {:.4g}{}: check dx, nx, "
                                  "dt and time.end; raise the limit with {} or run it anyway with --force",
                                  value / unit, unit_name, what, max / unit, unit_name, option)});
  };
  limit(static_cast<double>(d.particles), limits.particles, "SPH particles", "--max-particles", 1, "");
  limit(static_cast<double>(d.fnpf_nodes), limits.nodes, "FNPF nodes", "--max-nodes", 1, "");
  limit(static_cast<double>(std::max(d.steps, d.sph_substeps)), limits.steps, "time steps", "--max-steps", 1, "");
  limit(d.estimated_bytes, memory, "of memory", "--max-memory", 1e9, " GB");
  if (!over.empty()) throw InputError(over);
}

Derived derive(const io::Case& c) {
  Derived d;
  std::unique_ptr<waves::WaveTheory> theory;
  const double h_max = c.max_depth(c.tank_x_min, c.tank_x_max);
  if (c.waves) {
    theory = waves::make_wave_theory(*c.waves, h_max, c.gravity);
    d.period = theory->period();
    d.wavelength = theory->wavelength();
    d.kh = 2 * M_PI / d.wavelength * theory->depth();
    d.steepness = theory->height() / d.wavelength;
  }
  const double c_wave = theory ? d.wavelength / d.period : std::sqrt(c.gravity * h_max);
  double dt = c.dt ? *c.dt : 1e30;
  if (c.fnpf) {
    const auto& f = *c.fnpf;
    for (const auto& dom : f.domains) {
      const bool periodic = dom.sides == "periodic";
      const double dx = (dom.x_max - dom.x_min) / (periodic ? dom.nx : dom.nx - 1);
      if (!c.dt) dt = std::min(dt, f.courant * dx / c_wave);
      if (theory) d.points_per_wavelength.push_back(d.wavelength / dx);
      d.fnpf_nodes += static_cast<long>(dom.nx) * dom.nz;
    }
  }
  if (c.sph.present) {
    const auto& sp = c.sph;
    d.settle_time = sp.settle_time;
    const double H = theory ? theory->height() : 0.0;
    const double hs = c.max_depth(sp.x_min, sp.x_max);
    d.c0 = sp.c0 ? *sp.c0 : 10.0 * std::sqrt(c.gravity * (hs + H));
    d.h = sp.h_over_dx * sp.dx;
    if (sp.scheme == "dual") {  // sph/solver.hpp: at rest, where |u| <= U_ref
      const double u_ref = sp.reference_speed ? *sp.reference_speed : 0.1 * d.c0;
      d.sph_dt_advection = sp.cfl_advection * d.h / u_ref;
      const double n = std::ceil(d.sph_dt_advection / (sp.cfl_acoustic * d.h / d.c0) - 1e-9);
      d.sph_dt = d.sph_dt_advection / n;
    } else {
      d.sph_dt = c.cfl * d.h / d.c0;
    }
    if (H > 0) d.height_over_dx = H / sp.dx;
    // one open end (the other a wall or a sponge): all the transport is returned there
    if (c.coupling.present && c.coupling.return_current && theory && c.waves->type != "jonswap" &&
        c.coupling.regions.size() == 1) {
      const double depth = -c.bed(c.coupling.regions.front()[0]);
      d.return_current = c.gravity * H * H / (8.0 * c_wave * depth);
      d.return_window = c.coupling.return_current_window;
    }
    double area = 0.0;  // still-water area of the SPH domain
    for (int k = 0; k < 400; ++k) {
      const double x = sp.x_min + (sp.x_max - sp.x_min) * (k + 0.5) / 400;
      if (c.initial == "water_column" && x > c.column_x_max) continue;  // dry part
      area += -c.bed(x) * (sp.x_max - sp.x_min) / 400;
    }
    d.particles = static_cast<long>(area / (sp.dx * sp.dx));
    if (!c.dt) dt = std::min(dt, d.sph_dt_advection > 0 ? d.sph_dt_advection : d.sph_dt);
    d.sph_substeps = static_cast<long>(std::ceil(c.t_end / (c.dt ? *c.dt : d.sph_dt) - 1e-6));
  }
  if (dt >= 1e30) dt = 0.01;
  const double steps = std::ceil(c.t_end / dt - 1e-6);  // tolerate a rounded dt
  if (!(steps <= 1e10))
    throw InputError("time.end", fmt::format("time.end = {} s at dt = {:.3g} s gives {:.3g} steps (at "
                                             "most 1e10): check the value and its unit",
                                             c.t_end, dt, steps));
  d.steps = static_cast<long>(steps);
  d.dt = dt;
  if (c.fnpf) {
    // coupled multi-rate: the FNPF at its own dt; else at the run's
    const bool own = c.sph.present && c.fnpf->time_step_seconds;
    const double fnpf_steps = own ? std::ceil(c.t_end / *c.fnpf->time_step_seconds)
                                  : static_cast<double>(d.steps);
    d.estimated_seconds = fnpf_steps * static_cast<double>(d.fnpf_nodes) *
                          fnpf_seconds_per_node_step(c.fnpf->order);
  }
  // SPH: fluid-particle (sub-)steps per second on two threads, measured on regular case 6
  // (Gaussian) and scaled by the kernels' cost in the 200 000-particle bench
  // (docs/performance.md)
  // peak memory, measured on the dam break at dx 0.02 and 0.01 and on case 10 at nx 2400
  // and 24 000 (/usr/bin/time -v): about 1.8 kB per fluid particle there and 3 kB in the
  // coupled case 1 (ghosts, open boundary), 0.94 kB per FNPF node
  d.estimated_bytes = 15e6 + 3000.0 * static_cast<double>(d.particles) + 1000.0 * static_cast<double>(d.fnpf_nodes);
  if (d.particles > 0) {
    const bool gauss = c.sph.kernel == "gaussian", dual = c.sph.scheme == "dual";
    const double rate = dual ? (gauss ? 3.2e6 : 4.8e6) : (gauss ? 0.8e6 : 1.25e6);
    d.estimated_seconds += static_cast<double>(d.sph_substeps) * d.particles / rate;
    // the settling before t = 0 (sph.settle_time) at the SPH's dt
    if (c.sph.settle_time > 0) d.estimated_seconds += c.sph.settle_time / d.sph_dt * d.particles / rate;
  }
  return d;
}

struct RunState;

struct Simulation::Impl {
  io::Case c;
  Derived derived;
  std::unique_ptr<waves::WaveTheory> theory;
  std::vector<std::unique_ptr<fnpf::Tank>> tanks;
  std::unique_ptr<sph::Flume> flume;  // SPH runs
  std::shared_ptr<coupling::OpenBoundaries> open;  // its open ends (coupling: section)
  std::unique_ptr<coupling::TwoWayCoupling> two_way;  // SPH + FNPF (coupling.source fnpf)
  std::shared_ptr<coupling::FnpfFarField> far;  // the FNPF's states in time (coupled runs)
  std::unique_ptr<Stepper> stepper;  // the models above, one step at a time
  Stopwatch t_output;
  std::ofstream log;

  CsvRecorders csv_recorders(const std::string& dir, RunState& rs, const Extents* resume);
  void settle(RunState& rs);
  double fnpf_mass() const;
  double sph_mass() const;
  std::string split(double wall) const;
  void write_summary(const std::string& dir, const RunState& rs, const std::string& status,
                     const std::string& failure, int stopped_by, double wall);
  struct Fields;
  void write_fields(const std::string& dir, Fields& f, RunState& rs, double t);
  void checkpoint(const std::string& dir, RunState& rs, CsvRecorders& csv, Fields& f, double wall);
  double next_stop(const RunState& rs, double t_end, double eps) const;
  void states(Archive& a, RunState& rs);  // the run's state, in one order both ways
  void load(const std::string& dir, RunState& rs);
  void open_log(const std::string& dir, const RunState& rs, bool resumed);
  void start(RunState& rs);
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

  // index of the FNPF domain that samples x (the first that contains it)
  int tank_of(double x) const {
    for (std::size_t d = 0; d < tanks.size(); ++d)
      if (tanks[d]->contains(x)) return static_cast<int>(d);
    return -1;
  }

  void build() {
    derived = derive(c);
    const bool coupled = c.sph.present && c.fnpf;
    if (c.sph.present && c.fnpf && !(c.coupling.present && c.coupling.source == "fnpf"))
      throw InputError("coupling.source", "a case with both fnpf: and sph: sections couples them: "
                                          "add coupling: {source: fnpf, regions: [...]}");
    if (c.fnpf) build_tanks();
    if (!c.sph.present) {
      if (!c.fnpf) throw InputError("fnpf", "nothing to run: add an fnpf: section");
      return;
    }
    if (c.waves && !theory)
      theory = waves::make_wave_theory(*c.waves, c.max_depth(c.sph.x_min, c.sph.x_max), c.gravity);
    if (!c.coupling.present) {
      flume = std::make_unique<sph::Flume>(flume_config(c));
      return;
    }
    const coupling::OpenLayout layout = open_layout(c);
    flume = std::make_unique<sph::Flume>(flume_config(c), layout.ends);
    if (!coupled) {
      open = attach_open_boundaries(c, *flume, layout, analytic_far_field(c, io::generation_depth(c)));
      return;
    }
    std::vector<fnpf::Tank*> mtanks;
    for (auto& k : tanks) mtanks.push_back(k.get());
    if (c.initial != "still")
      throw InputError("initial.type", "a coupled run starts from still water (initial: {type: "
                                       "still}); the waves come in through the generation zone");
    far = std::make_shared<coupling::FnpfFarField>(mtanks);
    const double fnpf_dt = c.fnpf->time_step_seconds ? *c.fnpf->time_step_seconds : 0.0;
    const double smoothing = c.coupling.feedback_smoothing >= 0 ? c.coupling.feedback_smoothing
                                                                 : c.sph.h_over_dx * c.sph.dx;
    const auto kind = c.coupling.feedback == "eta_w"     ? coupling::FeedbackKind::eta_w
                      : c.coupling.feedback == "eta_phi" ? coupling::FeedbackKind::eta_phi
                                                         : coupling::FeedbackKind::eta;
    two_way = std::make_unique<coupling::TwoWayCoupling>(*flume, mtanks, far, fnpf_dt, smoothing,
                                                         kind);  // records t = 0
    open = attach_open_boundaries(c, *flume, layout, far);
    for (auto& k : tanks)
      for (std::size_t z = 0; z < k->zones().size(); ++z)
        if (k->zones()[z].kind == "coupling") two_way->feedback().add_zone(*k, z, *flume);
  }

  // The FNPF coupling zone of an open end: the region [L_a, L_b] itself, weighted
  // gamma = 1 - alpha_r (P20) so that the FNPF and the SPH blend alike (docs/design.md §4).
  // The FNPF domain ends at L_b (io/case_checks.cpp), so the zone ends at its wall.
  // With coupling.feedback_over: sph the zone goes on from L_b to x_far, where the weight
  // is 0 (the FNPF relaxed toward the SPH alone).
  fnpf::RelaxationZone coupling_zone(const coupling::OpenEndGeometry& g, double beta, double tau,
                                     std::optional<double> x_far = {}) {
    fnpf::RelaxationZone rz;
    rz.x_min = std::min(g.x_open, x_far.value_or(g.x_fluid));
    rz.x_max = std::max(g.x_open, x_far.value_or(g.x_fluid));
    rz.kind = "coupling";
    rz.beta = beta;
    rz.tau = tau;
    rz.interior_at_max = g.side < 0;  // the FNPF's own side: L_a
    rz.weight = [g](double x) { return 1.0 - g.alpha(x); };
    return rz;
  }

  void build_tanks() {
    const double h_max = c.max_depth(c.tank_x_min, c.tank_x_max);
    if (c.waves) theory = waves::make_wave_theory(*c.waves, h_max, c.gravity);
    const auto& f = *c.fnpf;
    for (const auto& dom : f.domains) {
      fnpf::TankConfig tc;
      tc.x_min = dom.x_min;
      tc.x_max = dom.x_max;
      tc.nx = dom.nx;
      tc.nz = dom.nz;
      tc.periodic = dom.sides == "periodic";
      tc.order = f.order;
      tc.clustered = f.sigma == "clustered";
      tc.stretch = f.sigma_stretch;
      tc.gravity = c.gravity;
      tc.solver = {f.tolerance, f.max_iterations, f.restart};
      tc.filter_every = f.filter_every;
      tc.filter_half_width = f.filter_half_width;
      tc.filter_order = f.filter_order;
      const double dx = (dom.x_max - dom.x_min) / (tc.periodic ? dom.nx : dom.nx - 1);
      double smoothing = 0.0;
      if (c.bathymetry) smoothing = c.bathymetry->smoothing > 0 ? c.bathymetry->smoothing : 2 * dx;
      const io::Case* cp = &c;
      tanks.push_back(std::make_unique<fnpf::Tank>(
          tc, [cp](double x) { return -cp->bed(x); }, smoothing));
    }
    // coupled: the open ends' geometry gives the coupling zones
    std::vector<coupling::OpenEndGeometry> ends;
    if (c.sph.present && c.coupling.present && c.coupling.source == "fnpf")
      ends = open_layout(c).zones;
    std::vector<bool> end_has_zone(ends.size(), false);
    // coupling.feedback_over: sph, each zone's far end: the SPH's other end, or half-way
    // to the other region's fluid side; within the FNPF domain holding the region
    auto far_of = [&](std::size_t e) -> std::optional<double> {
      if (c.coupling.feedback_over != "sph") return std::nullopt;
      const auto& g = ends[e];
      double x = g.side > 0 ? c.sph.x_max : c.sph.x_min;
      if (ends.size() == 2) x = 0.5 * (ends[0].x_fluid + ends[1].x_fluid);
      const int d = tank_of(0.5 * (g.x_open + g.x_fluid));
      if (d >= 0) x = std::clamp(x, tanks[d]->config().x_min, tanks[d]->config().x_max);
      return x;
    };
    auto end_of = [&](double x0, double x1) {
      for (std::size_t e = 0; e < ends.size(); ++e) {
        const double lo = std::min(ends[e].x_open, ends[e].x_fluid);
        const double hi = std::max(ends[e].x_open, ends[e].x_fluid);
        if (std::abs(lo - x0) < 1e-9 * (1 + std::abs(lo)) && std::abs(hi - x1) < 1e-9 * (1 + std::abs(hi)))
          return static_cast<int>(e);
      }
      return -1;
    };
    for (std::size_t zi = 0; zi < f.relaxation_zones.size(); ++zi) {
      const auto& z = f.relaxation_zones[zi];
      const int d = tank_of(0.5 * (z.x_min + z.x_max));
      fnpf::Tank& tank = *tanks[d];
      if (z.kind == "coupling") {
        const int e = end_of(z.x_min, z.x_max);
        if (e < 0)
          throw InputError(fmt::format("fnpf.relaxation_zones[{}]", zi),
                           fmt::format("coupling zone [{}, {}] is not one of coupling.regions: a "
                                       "coupling zone is a coupling region (and may be left out: "
                                       "each region makes its own)",
                                       z.x_min, z.x_max));
        end_has_zone[e] = true;
        tank.add_zone(coupling_zone(ends[e], z.beta, z.relaxation_time, far_of(e)));
        continue;
      }
      fnpf::RelaxationZone rz;
      rz.x_min = z.x_min;
      rz.x_max = z.x_max;
      rz.kind = z.kind;
      rz.beta = z.beta;                 // defaults resolved by the case reader
      rz.tau = z.relaxation_time;
      // the interior is on the side away from the nearer end of the domain
      rz.interior_at_max =
          (z.x_min - tank.config().x_min) <= (tank.config().x_max - z.x_max);
      if (z.kind == "generate") {
        const waves::WaveTheory* th = theory.get();
        const double tr = c.ramp_time;
        rz.target = [th, tr](double x, double t, double& eta, double& phi) {
          const double r = ramp(t, tr);
          const double e = th->eta(x, t);
          eta = r * e;
          phi = r * th->potential(x, e, t);
        };
      }
      tank.add_zone(std::move(rz));
    }
    for (std::size_t e = 0; e < ends.size(); ++e) {
      if (end_has_zone[e]) continue;
      const double xm = 0.5 * (ends[e].x_open + ends[e].x_fluid);
      const int d = tank_of(xm);
      if (d < 0)
        throw InputError("coupling.regions",
                         fmt::format("coupling region around x = {} m is not inside an FNPF domain", xm));
      tanks[d]->add_zone(coupling_zone(ends[e], c.coupling.beta, c.coupling.relaxation_time, far_of(e)));
    }
    // an extended coupling zone must not run into the FNPF's own zones
    if (c.coupling.feedback_over == "sph")
      for (const auto& tank : tanks)
        for (const auto& a : tank->zones()) {
          if (a.kind != "coupling") continue;
          for (const auto& b : tank->zones())
            if (&a != &b && b.kind != "coupling" && b.x_min < a.x_max - 1e-9 && b.x_max > a.x_min + 1e-9)
              throw InputError("coupling.feedback_over",
                               fmt::format("with feedback_over: sph the FNPF coupling zone covers "
                                           "[{}, {}] m, which the FNPF {} zone [{}, {}] overlaps; "
                                           "start that zone at or beyond {} m",
                                           a.x_min, a.x_max, b.kind, b.x_min, b.x_max,
                                           b.x_min > a.x_min ? a.x_max : a.x_min));
        }
    for (auto& tank : tanks) {
      const int nx = tank->grid().nx;
      std::vector<double> eta(nx, 0.0), phi(nx, 0.0);
      for (int i = 0; i < nx; ++i) {
        const double x = tank->grid().x(i);
        if (c.initial == "waves") {
          eta[i] = theory->eta(x, 0.0);
          phi[i] = theory->potential(x, eta[i], 0.0);
        } else if (c.initial == "standing_wave") {
          eta[i] = c.standing_amplitude * std::cos(2 * M_PI * x / c.standing_wavelength);
        }
      }
      tank->set_state(eta, phi);
    }
  }

  bool in_sph(double x) const {
    return flume && x >= c.sph.x_min - 1e-12 && x <= c.sph.x_max + 1e-12;
  }

  // SPH where it covers x, else the FNPF
  // at time t, the flume's time: with multi-rate stepping the FNPF runs up to one of its
  // steps ahead, so its gauges and probes are interpolated in time between its last two
  // states (the far field's records; linear: at most (omega dt_F)^2/8 of the amplitude low,
  // 5e-4 at T/100). Read from the FNPF's own state, the gauges ran 0.02 s early in the demo.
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

  void write_particles(const std::string& dir, io::PvdCollection& pvd, int index, double t) {
    ScopedTimer st(t_output);
    flume->detect_free_surface();
    const sph::Particles& P = flume->particles();
    io::VtuPiece piece;
    piece.x = P.x;
    piece.z = P.z;
    std::vector<double> kind(P.size()), fs(P.size()), id(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      piece.cells.push_back({static_cast<int>(i)});
      kind[i] = static_cast<double>(P.kind[i]);
      fs[i] = P.free_surface[i];
      id[i] = static_cast<double>(P.id[i]);
    }
    piece.point_data = {{"p", P.p}, {"rho", P.rho}, {"u", P.u}, {"w", P.w},
                        {"kind", kind}, {"free_surface", fs}, {"id", id}};
    const std::string name = fmt::format("sph_{:06d}.vtu", index);
    io::write_vtu(dir + "/fields/" + name, {piece});
    pvd.add(t, name);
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
    io::write_vtu(dir + "/fields/" + name, pieces);
    pvd.add(two_way ? two_way->fnpf_time() : t, name);  // multi-rate: the FNPF's own time
  }
};

Simulation::Simulation(io::Case c) : impl_(std::make_unique<Impl>()) {
  impl_->c = std::move(c);
  impl_->build();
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
  void serialize(Archive& a) {
    a.section("run");
    a(step), a(t), a(next_gauge), a(next_field), a(next_checkpoint), a(last_field_t);
    a(field_index), a(particle_sum), a(M0), a(M0_sph), a(M0_fnpf), a(particles0), a(wall);
    a(resumes), a(settled), a(settle_steps), a(settle_kinetic_peak), a(settle_kinetic_end);
    a(settle_wall), a(open_settle), a(files), a(pvd_sph), a(pvd_fnpf), a(probe_dry), a(samples);
  }
};

void Simulation::Impl::states(Archive& a, RunState& rs) { a(rs), a(*stepper), a(t_output); }

// The run's state from DIR's checkpoint (refused: InputError, exit 2)
void Simulation::Impl::load(const std::string& dir, RunState& rs) {
  Archive a = Archive::for_loading(read_checkpoint(dir, c.physics_hash));
  try {
    states(a, rs);
    if (!a.at_end()) throw ArchiveError("checkpoint: bytes left after the run's state");
  } catch (const ArchiveError& e) {
    throw InputError(std::vector<Diagnostic>{{checkpoint_path(dir), 0, 0, "--resume", e.what()}});
  }
}

void Simulation::Impl::open_log(const std::string& dir, const RunState& rs, bool resumed) {
  fs::create_directories(dir + "/fields");
  log.open(dir + "/log.txt", resumed ? std::ios::app : std::ios::trunc);
  if (!log) throw std::runtime_error("cannot write to output directory " + dir);
  if (resumed) {
    log << fmt::format("resumed at t = {:.6g} s, step {}, from {}\n", rs.t, rs.step, checkpoint_path(dir));
  } else {
    log << "hywave run " << c.file << "\ncase " << c.name << "\n";
    for (const auto& l : derived.lines()) log << l << "\n";
  }
  log.flush();
}

// A fresh run: the settling, the ledger's start and the output schedule
void Simulation::Impl::start(RunState& rs) {
  if (flume && c.sph.settle_time > 0) settle(rs);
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
    o << fmt::format("{:.6f}", t);
    for (const auto& g : c.gauges) o << fmt::format(",{:.8e}", eta_at(g.x, t));
    o << "\n";
  }, resume));
  if (theory)
    out.add(std::make_unique<CsvRecorder>(dir, "theory.csv", "t" + names + "\n", [this](std::ostream& o, double t) {
      o << fmt::format("{:.6f}", t);
      for (const auto& g : c.gauges) o << fmt::format(",{:.8e}", theory->eta(g.x, t));
      o << "\n";
    }, resume));
  if (!c.probes.empty()) {
    std::string h = "t";
    for (const auto& p : c.probes) h += "," + p.name + ".p," + p.name + ".u," + p.name + ".w";
    rs.probe_dry.resize(c.probes.size(), 0);
    out.add(std::make_unique<CsvRecorder>(dir, "probes.csv", h + "\n", [this, &rs](std::ostream& o, double t) {
      o << fmt::format("{:.6f}", t);
      for (std::size_t k = 0; k < c.probes.size(); ++k) {
        double pp, u, w;
        probe(c.probes[k].x, c.probes[k].z, t, pp, u, w);
        if (std::isnan(u)) ++rs.probe_dry[k];
        o << fmt::format(",{:.8e},{:.8e},{:.8e}", pp, u, w);
      }
      o << "\n";
    }, resume));
  }
  // SPH: energy budget (kinetic, potential, compressible)
  if (flume)
    out.add(std::make_unique<CsvRecorder>(
        dir, "energy.csv", "t,kinetic,potential,compressible,total,particles,mass\n",
        [this](std::ostream& o, double t) {
          const auto e = flume->energy();
          o << fmt::format("{:.6f},{:.10e},{:.10e},{:.10e},{:.10e},{},{:.10e}\n", t, e.kinetic,
                           e.potential, e.compressible, e.total(), flume->fluid_count(), flume->fluid_mass());
        }, resume));
  // Open ends: each end's far-field inflow and the SPH's net mass in through it, and the
  // return current (docs/case-format.md, open_boundary.csv)
  if (open && !open->empty()) {
    std::string h = "t";
    for (const auto& e : open->ends()) {
      const std::string side = e->geometry().side > 0 ? "left" : "right";
      h += "," + side + "_q_below," + side + "_q_above," + side + "_mass_in";
    }
    out.add(std::make_unique<CsvRecorder>(dir, "open_boundary.csv", h + ",U_r\n", [this](std::ostream& o, double t) {
      o << fmt::format("{:.6f}", t);
      const std::vector<coupling::EndInflow> q = open->far_inflow_per_end(t);
      const std::vector<double>& net = open->net_inflow_per_end();
      for (std::size_t k = 0; k < q.size(); ++k)
        o << fmt::format(",{:.8e},{:.8e},{:.8e}", q[k].below, q[k].above, net[k]);
      const auto* rc = open->return_current();
      o << fmt::format(",{:.8e}\n", rc ? rc->velocity() : 0.0);
    }, resume));
  }
  return out;
}

// sph.settle_time: the SPH settles before t = 0 (sph::Flume::settle); the run, its ledger
// and its outputs start after it
void Simulation::Impl::settle(RunState& rs) {
  // default: about the critical damping 1 / (2 omega_1) of the SPH domain's gravest
  // seiche, omega_1 = pi sqrt(g d) / (2 L) with one end held (open) and one wall: slower
  // damping lets the seiche ring, faster freezes the particles' rearrangement
  const double depth = c.max_depth(c.sph.x_min, c.sph.x_max);
  const double tau = c.sph.settle_damping_time > 0
                         ? c.sph.settle_damping_time
                         : (c.sph.x_max - c.sph.x_min) / (M_PI * std::sqrt(c.gravity * depth));
  const double w0 = wall_now();
  const sph::Flume::SettleReport settled = flume->settle(c.sph.settle_time, tau);  // timed apart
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

void Simulation::Impl::write_summary(const std::string& dir, const RunState& rs, const std::string& status,
                                     const std::string& failure, int stopped_by, double wall) {
  const double t = rs.t;
  const std::int64_t step = rs.step;
  nlohmann::json js;
  js["case"] = c.name;
  js["status"] = status;
  if (!failure.empty()) js["failure"] = failure;
  if (stopped_by) js["stopped_by"] = stopped_by == SIGTERM ? "SIGTERM" : stopped_by == SIGINT ? "SIGINT" : "signal";
  js["steps"] = step;
  js["simulated_time"] = t;
  js["wall_seconds"] = wall;  // all parts of the run (resumes included)
  js["resumes"] = rs.resumes;
  if (status != "unstable") js["checkpoint"] = {{"file", "checkpoint/state.bin"}, {"time", t}, {"step", step}};
  js["threads"] = omp_get_max_threads();  // OpenMP threads the run had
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
  if (!tanks.empty()) js["fnpf"]["nodes"] = derived.fnpf_nodes;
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
  std::ofstream(dir + "/summary.json") << js.dump(2) << "\n";
  log << fmt::format("status {} after {} steps, t = {:.4f} s, wall {:.2f} s\n", status, step, t, wall);
}

// The fields (fields/sph_*.vtu, fnpf_*.vtu) and their ParaView collections
struct Simulation::Impl::Fields {
  std::unique_ptr<io::PvdCollection> sph, fnpf;
  Fields(Impl& m, const std::string& dir, const RunState* resumed) {
    if (m.flume) sph = std::make_unique<io::PvdCollection>(dir + "/fields/sph.pvd");
    if (!m.tanks.empty()) fnpf = std::make_unique<io::PvdCollection>(dir + "/fields/fnpf.pvd");
    if (resumed && sph) sph->restore(resumed->pvd_sph);
    if (resumed && fnpf) fnpf->restore(resumed->pvd_fnpf);
  }
};

void Simulation::Impl::write_fields(const std::string& dir, Fields& f, RunState& rs, double t) {
  if (f.sph) write_particles(dir, *f.sph, rs.field_index, t);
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
  write_checkpoint(dir, c.physics_hash, a.bytes());
  log << fmt::format("checkpoint at t = {:.6g} s, step {} ({:.1f} MB, {:.2f} s)\n", rs.t, rs.step,
                     a.bytes().size() / 1e6, wall_now() - w0);
  log.flush();
}

// The next output time: the SPH's (dual) steps land on it. An end within eps of an output
// time lands on that time, so that a run ended there and resumed with a raised time.end
// takes the steps of the longer run.
double Simulation::Impl::next_stop(const RunState& rs, double t_end, double eps) const {
  double t_stop = rs.next_gauge;
  if (c.fields_every > 0) t_stop = std::min(t_stop, rs.next_field);
  if (c.checkpoint_every > 0) t_stop = std::min(t_stop, rs.next_checkpoint);
  return t_stop > t_end + eps ? t_end : t_stop;
}

// Whether a scheduled output (at `next`, every `every` s) is due at t; moves `next` on.
static bool due(double t, double& next, double every, double eps) {
  if (!(every > 0) || t < next - eps) return false;
  while (next <= t + eps) next += every;
  return true;
}

int Simulation::run(const RunOptions& opt) {
  Impl& m = *impl_;
  const io::Case& c = m.c;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const std::string dir = opt.out_dir.empty() ? "out/" + c.name : opt.out_dir;
  RunState rs;
  if (opt.resume) m.load(dir, rs), ++rs.resumes;  // refused before anything in DIR is touched
  m.open_log(dir, rs, opt.resume);
  const double t_end = m.flume ? c.t_end : m.derived.steps * m.derived.dt;
  const double eps = 1e-9 * std::max(1.0, t_end);
  CsvRecorders csv = m.csv_recorders(dir, rs, opt.resume ? &rs.files : nullptr);
  Impl::Fields fields(m, dir, opt.resume ? &rs : nullptr);
  auto sample = [&](double t) {
    ScopedTimer st(m.t_output);
    ++rs.samples;
    csv.sample(t);
  };
  if (!opt.resume) {
    m.start(rs);
    sample(0.0);
    if (c.fields_every > 0) m.write_fields(dir, fields, rs, 0.0);
  }
  const double wall0 = wall_now(), t0 = rs.t;
  const std::int64_t step0 = rs.step;  // this part of the run starts here
  double last_progress = wall0, last_checkpoint = wall0;
  std::string status = "completed", failure;
  std::exception_ptr failure_ptr;
  install_stop_handlers();
  int stopped_by = 0;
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
      if ((by_time || (c.checkpoint_wall > 0 && now - last_checkpoint >= 60.0 * c.checkpoint_wall)) &&
          t < t_end - eps) {  // (the end writes its own)
        m.checkpoint(dir, rs, csv, fields, rs.wall + (now - wall0));
        last_checkpoint = wall_now();
      }
      if ((stopped_by = stop_signal()) != 0) {
        status = "stopped";
        break;
      }
      if (now - last_progress > c.progress_every) {
        csv.flush();  // current files for long runs
        const double el = now - wall0;
        if (opt.progress)
          std::cerr << fmt::format("\r[hywave] t = {:8.3f} / {:.3f} s  {:7.1f} steps/s  ETA {:6.0f} s{} ",
                                   t, t_end, (rs.step - step0) / el, (t_end - t) / ((t - t0) / el),
                                   m.split(rs.wall + el))
                    << std::flush;
        last_progress = now;
      }
    }
  } catch (const UnstableError& e) {
    status = "unstable";
    failure = e.what();
    failure_ptr = std::current_exception();
  }
  if (opt.progress) std::cerr << "\n";
  if (status == "unstable") {
    // FNPF: the last good state; SPH and coupled: the state where it failed (which may be
    // too broken to write: the FNPF's kinematics need a solve; the run's failure is what
    // is reported either way)
    try {
      m.write_fields(dir, fields, rs, rs.t);
    } catch (const std::exception& e) {
      m.log << "could not write the fields of the failed state: " << e.what() << "\n";
    }
  } else if (status == "completed" && c.fields_every > 0 && rs.t != rs.last_field_t) {
    m.write_fields(dir, fields, rs, rs.t);  // the final state, unless the last step's fields were it
  }
  // completed or stopped: a checkpoint to go on from (a raised time.end, or the rest);
  // an unstable state is not one, and the last good checkpoint stays
  const double wall = rs.wall + (wall_now() - wall0);
  if (status != "unstable") m.checkpoint(dir, rs, csv, fields, wall);
  csv.flush();
  m.write_summary(dir, rs, status, failure, stopped_by, wall);
  if (!failure.empty()) {
    m.log << failure << "\n";
    std::rethrow_exception(failure_ptr);
  }
  return stopped_by;
}

}  // namespace hywave

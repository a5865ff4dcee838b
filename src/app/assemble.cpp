#include "app/assemble.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/error.hpp"
#include "coupling/fnpf_far_field.hpp"
#include "coupling/two_way.hpp"
#include "fnpf/tank.hpp"
#include "io/case_checks.hpp"
#include "sph/kernel.hpp"
#include "waves/ramp.hpp"
#include "waves/wave_theory.hpp"

namespace hywave {

namespace {

// Cost model of one FNPF time step, from `make bench` on the development machine
// (docs/performance.md): seconds per node per step, by stencil order.
double fnpf_seconds_per_node_step(int order) { return (0.2 + 0.075 * (order + 1)) * 1e-6; }
// the same of the 3D FNPF (multigrid-preconditioned GMRES): 1.8 to 2.7 us per node and step
// at order 6 on one thread, measured on the 3D channel of case 10 at nx = 121 and 241
// (cases/verification/fnpf3d_channel.yaml) and on the basin (fnpf3d_basin.yaml), about
// 2.5 to 3.7 times the 2D model's; taken as 4 times it, an upper bound
double fnpf3d_seconds_per_node_step(int order) { return 4.0 * fnpf_seconds_per_node_step(order); }

// The case's choices as the models' own types
sph::KernelType kernel_type(io::SphKernel k) {
  return k == io::SphKernel::wendland_c2 ? sph::KernelType::wendland_c2 : sph::KernelType::gaussian;
}

sph::ChamberConfig::Pto pto_of(io::ChamberPto p) {
  using Pto = sph::ChamberConfig::Pto;
  switch (p) {
    case io::ChamberPto::constant: return Pto::constant;
    case io::ChamberPto::linear: return Pto::linear;
    case io::ChamberPto::quadratic: return Pto::quadratic;
    case io::ChamberPto::open: break;
  }
  return Pto::open;
}

coupling::FeedbackKind feedback_of(io::Feedback f) {
  switch (f) {
    case io::Feedback::eta_w: return coupling::FeedbackKind::eta_w;
    case io::Feedback::eta_phi: return coupling::FeedbackKind::eta_phi;
    case io::Feedback::eta: break;
  }
  return coupling::FeedbackKind::eta;
}

}  // namespace

std::vector<std::string> Derived::lines() const {
  std::vector<std::string> s;
  if (period > 0) {
    s.push_back(fmt::format("wave period        T   = {:.4f} s", period));
    s.push_back(fmt::format("wave length        L   = {:.4f} m", wavelength));
    s.push_back(fmt::format("relative depth     kh  = {:.4f}", kh));
    s.push_back(fmt::format("steepness          H/L = {:.4f}", steepness));
    for (std::size_t d = 0; d < points_per_wavelength.size(); ++d)
      s.push_back(d < points_per_wavelength_y.size()
                      ? fmt::format("FNPF domain {}: points per wavelength L/dx = {:.1f}, L/dy = {:.1f}", d,
                                    points_per_wavelength[d], points_per_wavelength_y[d])
                      : fmt::format("FNPF domain {}: points per wavelength L/dx = {:.1f}", d,
                                    points_per_wavelength[d]));
  }
  for (std::size_t d = 0; d < grids3.size(); ++d)
    s.push_back(fmt::format("FNPF domain {}: 3D grid nx x ny x nz = {} x {} x {}, dx = {:.5g} m, dy = {:.5g} m", d,
                            grids3[d].nx, grids3[d].ny, grids3[d].nz, grids3[d].dx, grids3[d].dy));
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
  if (forced_steps > 0)
    s.push_back(fmt::format("                         ({} of them land on output times: output.gauges_every or "
                            "fields_every is below the SPH's step)", forced_steps));
  if (structure_ghosts > 0)
    s.push_back(fmt::format("structure ghosts       ~ {} (each face and vertex adds its own)", structure_ghosts));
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

// The structures' ghosts as sph::Structures::create makes them: each lattice site inside
// a polygon within `support` of its surface, once per face and convex vertex within two
// supports of it (check's cost and memory estimates). The sites are visited edge by edge,
// each counted at its nearest edge, so that the work follows the polygons' perimeters.
static long structure_ghosts(const io::Case& c, double support) {
  const double dx = c.sph.dx, x0 = c.sph.x_min, z0 = -c.max_depth(c.sph.x_min, c.sph.x_max);
  const auto seg = [](double x, double z, const std::array<double, 2>& a, const std::array<double, 2>& b) {
    const double ex = b[0] - a[0], ez = b[1] - a[1], l2 = ex * ex + ez * ez;
    const double t = l2 > 0 ? std::clamp(((x - a[0]) * ex + (z - a[1]) * ez) / l2, 0.0, 1.0) : 0.0;
    return std::hypot(x - a[0] - t * ex, z - a[1] - t * ez);
  };
  long ghosts = 0;
  for (const auto& st : c.structures) {
    const auto& q = st.polygon;
    const std::size_t n = q.size();
    const auto inside = [&](double x, double z) {
      bool in = false;
      for (std::size_t k = 0, m = n - 1; k < n; m = k++)
        if ((q[k][1] > z) != (q[m][1] > z) && x < (q[m][0] - q[k][0]) * (z - q[k][1]) / (q[m][1] - q[k][1]) + q[k][0])
          in = !in;
      return in;
    };
    for (std::size_t e = 0; e < n; ++e) {
      const auto &a = q[e], &b = q[(e + 1) % n];
      // the sites within a support of edge e, within the SPH domain and the water's reach
      const double lo = std::max(std::min(a[0], b[0]) - support, c.sph.x_min);
      const double hi = std::min(std::max(a[0], b[0]) + support, c.sph.x_max);
      const double bot = std::max(std::min(a[1], b[1]) - support, z0);
      const double top = std::min(std::max(a[1], b[1]) + support, z0 + 3.0 * std::abs(z0) + 1.0);
      if (!(lo <= hi && bot <= top)) continue;
      for (long j = static_cast<long>(std::floor((bot - z0) / dx)); j <= std::ceil((top - z0) / dx); ++j)
        for (long i = static_cast<long>(std::floor((lo - x0) / dx)); i <= std::ceil((hi - x0) / dx); ++i) {
          const double x = x0 + (i + 0.5) * dx, z = z0 + (j + 0.5) * dx, d = seg(x, z, a, b);
          if (d > support || !inside(x, z)) continue;
          bool nearest = true;  // (ties to the lower edge)
          for (std::size_t k = 0; k < n && nearest; ++k)
            if (k != e) {
              const double dk = seg(x, z, q[k], q[(k + 1) % n]);
              nearest = dk > d || (dk == d && k > e);
            }
          if (!nearest) continue;
          for (std::size_t k = 0; k < n; ++k) {
            ghosts += seg(x, z, q[k], q[(k + 1) % n]) <= 2.0 * support;         // a face
            ghosts += std::hypot(x - q[k][0], z - q[k][1]) <= 2.0 * support;  // a vertex
          }
        }
    }
  }
  return ghosts;
}

// derive()'s SPH part: the sound speed, h, the steps and sub-steps (outputs more often than
// the SPH's step force their own), the still water's particles, the structures' ghosts, the
// return current it expects; `dt` is lowered to the SPH's step unless the case fixes it
static void derive_sph(Derived& d, const io::Case& c, const waves::WaveTheory* theory, double c_wave, double& dt) {
  const auto& sp = c.sph;
  d.settle_time = sp.settle_time;
  const double H = theory ? theory->height() : 0.0;
  const sph::SolverConfig sc = flume_config(c, theory).solver;  // what the run's SPH is built with
  d.c0 = sc.c0;
  d.h = sc.h();
  if (sc.scheme == sph::Scheme::dual) {  // sph/solver.hpp: at rest, where |u| <= U_ref
    d.sph_dt_advection = sc.cfl_advection * d.h / sph::reference_speed(sc);
    const double n = std::ceil(d.sph_dt_advection / (sc.cfl_acoustic * d.h / d.c0) - 1e-9);
    d.sph_dt = d.sph_dt_advection / n;
  } else {
    d.sph_dt = sc.cfl * d.h / d.c0;
  }
  if (H > 0) d.height_over_dx = H / sp.dx;
  // one open end (the other a wall or a sponge): all the transport is returned there
  if (c.coupling.present && c.coupling.return_current && theory && c.waves->type != waves::WaveType::jonswap &&
      c.coupling.regions.size() == 1) {
    const double depth = -c.bed(c.coupling.regions.front()[0]);
    d.return_current = c.gravity * H * H / (8.0 * c_wave * depth);
    d.return_window = c.coupling.return_current_window.value();
  }
  double area = 0.0;  // still-water area of the SPH domain
  for (int k = 0; k < 400; ++k) {
    const double x = sp.x_min + (sp.x_max - sp.x_min) * (k + 0.5) / 400;
    if (c.initial == io::Initial::water_column && x > c.column_x_max) continue;  // dry part
    area += -c.bed(x) * (sp.x_max - sp.x_min) / 400;
  }
  for (const auto& st : c.structures) {  // less the structures' parts below the still level
    const auto& q = st.polygon;
    const double z0 = std::min_element(q.begin(), q.end(), [](auto& a, auto& b) { return a[1] < b[1]; })->at(1);
    // the polygon clipped to z <= 0 (Sutherland-Hodgman against one line), then its area
    std::vector<std::array<double, 2>> clip;
    for (std::size_t k = 0; k < q.size(); ++k) {
      const auto& a = q[k];
      const auto& b = q[(k + 1) % q.size()];
      if (a[1] <= 0.0) clip.push_back(a);
      if ((a[1] < 0.0) != (b[1] < 0.0) && a[1] != b[1])
        clip.push_back({a[0] + (b[0] - a[0]) * (0.0 - a[1]) / (b[1] - a[1]), 0.0});
    }
    double a2 = 0.0;
    for (std::size_t k = 0; k < clip.size(); ++k)
      a2 += clip[k][0] * clip[(k + 1) % clip.size()][1] - clip[(k + 1) % clip.size()][0] * clip[k][1];
    if (z0 < 0.0) area -= std::max(0.0, 0.5 * a2);
  }
  d.particles = static_cast<long>(std::max(0.0, area) / (sp.dx * sp.dx));
  d.structure_ghosts = structure_ghosts(c, io::support_over_h(sp.kernel) * d.h);
  if (!c.dt) dt = std::min(dt, d.sph_dt_advection > 0 ? d.sph_dt_advection : d.sph_dt);
  d.sph_substeps = static_cast<long>(std::ceil(c.t_end / (c.dt ? *c.dt : d.sph_dt) - 1e-6));
  // the SPH's steps land on each output time (gauges, fields): outputs more often than
  // its own step force steps of their own
  const double every = c.fields_every > 0 ? std::min(c.gauges_every, c.fields_every) : c.gauges_every;
  const double own = c.dt ? *c.dt : (d.sph_dt_advection > 0 ? d.sph_dt_advection : d.sph_dt);
  if (every < own) {
    d.forced_steps = static_cast<long>(std::min(1e12, std::ceil(c.t_end / every - 1e-6)));
    d.sph_substeps = std::max(d.sph_substeps, d.forced_steps);
  }
}

// derive()'s 3D FNPF part: each domain's grid, its points per wavelength in x and y, and
// the Courant step dt = courant min(dx, dy) / c unless the case fixes it
static void derive_fnpf3(Derived& d, const io::Case& c, double wavelength, double c_wave, double& dt) {
  const auto& f = *c.fnpf;
  for (const auto& dom : f.domains) {
    Derived::Grid3 g{dom.nx, dom.ny, dom.nz, 0.0, 0.0};
    g.dx = (dom.x_max - dom.x_min) / (dom.sides == io::Sides::periodic ? dom.nx : dom.nx - 1);
    g.dy = (dom.y_max - dom.y_min) / (dom.y_sides == io::Sides::periodic ? dom.ny : dom.ny - 1);
    if (!c.dt) dt = std::min(dt, f.courant * std::min(g.dx, g.dy) / c_wave);
    if (wavelength > 0) {
      d.points_per_wavelength.push_back(wavelength / g.dx);
      d.points_per_wavelength_y.push_back(wavelength / g.dy);
    }
    d.fnpf_nodes += static_cast<long>(dom.nx) * dom.ny * dom.nz;
    d.grids3.push_back(g);
  }
}

Derived derive(const io::Case& c) {
  Derived d;
  std::unique_ptr<waves::WaveTheory> theory;
  const double h_max = c.three_d() ? c.max_depth_nodes() : c.max_depth(c.tank_x_min, c.tank_x_max);
  if (c.waves) {
    theory = io::make_wave_theory(c, h_max);
    d.period = theory->period();
    d.wavelength = theory->wavelength();
    d.kh = 2 * M_PI / d.wavelength * theory->depth();
    d.steepness = theory->height() / d.wavelength;
  }
  const double c_wave = theory ? d.wavelength / d.period : std::sqrt(c.gravity * h_max);
  double dt = c.dt ? *c.dt : 1e30;
  if (c.three_d()) {
    derive_fnpf3(d, c, d.wavelength, c_wave, dt);
  } else if (c.fnpf) {
    const auto& f = *c.fnpf;
    for (const auto& dom : f.domains) {
      const bool periodic = dom.sides == io::Sides::periodic;
      const double dx = (dom.x_max - dom.x_min) / (periodic ? dom.nx : dom.nx - 1);
      if (!c.dt) dt = std::min(dt, f.courant * dx / c_wave);
      if (theory) d.points_per_wavelength.push_back(d.wavelength / dx);
      d.fnpf_nodes += static_cast<long>(dom.nx) * dom.nz;
    }
  }
  if (c.sph.present) derive_sph(d, c, theory.get(), c_wave, dt);
  if (dt >= 1e30) dt = 0.01;
  const double steps = std::max(std::ceil(c.t_end / dt - 1e-6), static_cast<double>(d.forced_steps));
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
                          (c.three_d() ? fnpf3d_seconds_per_node_step(c.fnpf->order)
                                       : fnpf_seconds_per_node_step(c.fnpf->order));
  }
  // SPH: fluid-particle (sub-)steps per second on two threads, measured on regular case 6
  // (Gaussian) and scaled by the kernels' cost in the 200 000-particle bench
  // (docs/performance.md)
  // peak memory, measured on the dam break at dx 0.02 and 0.01 and on case 10 at nx 2400
  // and 24 000 (/usr/bin/time -v): about 1.8 kB per fluid particle there and 3 kB in the
  // coupled case 1 (ghosts, open boundary), 0.94 kB per FNPF node
  d.estimated_bytes = 15e6 + 3000.0 * static_cast<double>(d.particles + d.structure_ghosts) +
                      1000.0 * static_cast<double>(d.fnpf_nodes);
  if (d.particles > 0) {
    const bool gauss = c.sph.kernel == io::SphKernel::gaussian, dual = c.sph.scheme == io::SphScheme::dual;
    const double rate = dual ? (gauss ? 3.2e6 : 4.8e6) : (gauss ? 0.8e6 : 1.25e6);
    // a structure's ghost costs about kGhostCost fluid particles: its node's sum over its
    // neighbours at every sub-step, and its own pairs (docs/validation/hostile_input.md)
    constexpr double kGhostCost = 12.0;
    const double work = static_cast<double>(d.particles) + kGhostCost * static_cast<double>(d.structure_ghosts);
    d.estimated_seconds += static_cast<double>(d.sph_substeps) * work / rate;
    // the settling before t = 0 (sph.settle_time) at the SPH's dt
    if (c.sph.settle_time > 0) d.estimated_seconds += c.sph.settle_time / d.sph_dt * d.particles / rate;
  }
  return d;
}


sph::FlumeConfig flume_config(const io::Case& c, const waves::WaveTheory* waves) {
  const io::SphSettings& s = c.sph;
  sph::FlumeConfig f;
  f.x_min = s.x_min;
  f.x_max = s.x_max;
  if (c.bathymetry && !c.bathymetry->points.empty())
    f.bed = c.bathymetry->points;
  else
    f.bed = {{s.x_min, -c.water_depth}};
  const double d = c.max_depth(s.x_min, s.x_max);
  std::unique_ptr<waves::WaveTheory> own;
  if (c.waves && !waves) own = io::make_wave_theory(c, d);
  const waves::WaveTheory* theory = waves ? waves : own.get();
  if (theory) f.wave_height = theory->height();
  sph::SolverConfig& cfg = f.solver;
  cfg.dx = s.dx;
  cfg.h_over_dx = s.h_over_dx;
  cfg.kernel = kernel_type(s.kernel);
  cfg.rho0 = c.rho0;
  cfg.c0 = s.c0 ? *s.c0 : 10.0 * std::sqrt(c.gravity * (d + f.wave_height));  // docs/design.md §3
  cfg.gz = -c.gravity;
  cfg.delta = s.delta;
  cfg.viscosity = s.viscosity == io::SphViscosity::riemann ? sph::Viscosity::riemann : sph::Viscosity::artificial;
  cfg.alpha = s.alpha.value_or(sph::default_alpha(cfg.viscosity));
  cfg.riemann_limiter = s.riemann_limiter;
  cfg.cfl = c.cfl;
  cfg.scheme = s.scheme == io::SphScheme::paper ? sph::Scheme::paper : sph::Scheme::dual;
  cfg.cfl_advection = s.cfl_advection;
  cfg.cfl_acoustic = s.cfl_acoustic;
  if (s.reference_speed) cfg.reference_speed = *s.reference_speed;
  if (c.dt) cfg.fixed_dt = *c.dt;
  using Start = sph::FlumeConfig::Start;
  f.start = c.initial == io::Initial::standing_wave  ? Start::standing_wave
            : c.initial == io::Initial::water_column ? Start::water_column
                                                     : Start::still;
  f.standing_amplitude = c.standing_amplitude;
  f.standing_wavelength = c.standing_wavelength;
  f.column_x_max = c.column_x_max;
  if (s.wave_maker) {
    if (!theory) throw InputError("sph.wave_maker", "a wave maker needs a waves: section (height, period)");
    f.piston = sph::FlumeConfig::Piston{theory->height(), theory->period(), c.ramp_time, s.wave_maker_order};
  }
  for (const auto& z : s.damping_zones) f.damping_zones.push_back({z[0], z[1]});
  f.surface_reading = s.surface_reading == io::SurfaceReading::volume ? sph::SurfaceReading::volume
                                                                     : sph::SurfaceReading::fraction;
  f.ghost_mls = s.ghost_interpolation == io::GhostInterpolation::mls;
  if (c.budget) f.budget_window = c.budget_window.value_or(std::array<double, 2>{s.x_min, s.x_max});
  for (const auto& st : c.structures) f.structures.push_back({st.name, st.polygon});
  for (const auto& ch : c.chambers) {
    sph::ChamberConfig k;
    k.name = ch.name;
    k.x_min = ch.x_min, k.x_max = ch.x_max, k.ceiling = ch.ceiling;
    k.pto = pto_of(ch.pto);
    k.pressure = ch.pressure, k.ramp_time = ch.ramp_time, k.coefficient = ch.coefficient;
    k.opening_ratio = ch.opening_ratio, k.discharge_coefficient = ch.discharge_coefficient;
    k.compressible = ch.compressible, k.p_atm = ch.p_atm, k.gamma = ch.gamma;
    k.samples = ch.samples, k.filter_time = ch.filter_time;
    f.chambers.push_back(k);
  }
  return f;
}

std::unique_ptr<coupling::FarField> analytic_far_field(const io::Case& c, double depth) {
  const io::FarField s = c.coupling.source;
  const std::optional<double> ramp = c.coupling.ramp_time;
  if (s == io::FarField::still) return std::make_unique<coupling::StillWater>();
  if (s == io::FarField::current)
    return std::make_unique<coupling::UniformCurrent>(c.coupling.current, ramp.value_or(0.0));
  if (s == io::FarField::theory) {
    if (!c.waves) throw InputError("coupling.source", "source 'theory' needs a waves: section");
    return std::make_unique<coupling::TheoryFarField>(io::make_wave_theory(c, depth),
                                                      ramp.value_or(c.ramp_time));
  }
  throw InputError("coupling.source", "source '" + std::string(io::word_of(s)) +
                                          "' is not an analytic far field (theory, still or current)");
}

coupling::OpenLayout open_layout(const io::Case& c) {
  const sph::Kernel K(kernel_type(c.sph.kernel), c.sph.h_over_dx * c.sph.dx);
  std::size_t i = 0;
  try {
    return coupling::open_layout(c.sph.x_min, c.sph.x_max, c.coupling.regions, c.coupling.beta,
                                 coupling::open_width(K, c.sph.dx), &i);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("coupling.regions[{}]", i), e.what());
  }
}

std::shared_ptr<coupling::OpenBoundaries> attach_open_boundaries(const io::Case& c, sph::Flume& flume,
                                                                 const coupling::OpenLayout& layout,
                                                                 std::shared_ptr<const coupling::FarField> far) {
  const sph::Solver& S = flume.solver();
  coupling::OpenBoundarySettings s;
  s.dx = c.sph.dx;
  s.fluid = sph::Fluid{c.rho0, S.config().c0, c.gravity};
  s.z_top = flume.z_top();
  s.fit_terms = c.coupling.open_fit == io::OpenFit::linear    ? 3
                : c.coupling.open_fit == io::OpenFit::shepard ? 1
                                                              : 6;
  s.relax_w = c.coupling.relax_w;
  s.surface_particles = c.coupling.surface_particles;
  // the dual scheme's advection steps blend as the paper scheme's steps would over them
  if (S.config().scheme == sph::Scheme::dual) s.blend_dt = c.cfl * S.config().h() / S.config().c0;
  s.inflow = c.coupling.open_inflow == io::OpenInflow::segments ? coupling::OpenBoundarySettings::Inflow::segments
                                                                 : coupling::OpenBoundarySettings::Inflow::rows;
  sph::WallGeometry bed;  // the bed, as the flume has it
  bed.bed = flume.config().bed;
  return coupling::attach_open_boundaries(s, [bed](double x) { return bed.bed_z(x); },
                                          c.coupling.return_current ? c.coupling.return_current_window.value() : 0.0,
                                          flume, layout, std::move(far));
}

// index of the FNPF domain that samples x (the first that contains it)
int Models::tank_of(double x) const {
  for (std::size_t d = 0; d < tanks.size(); ++d)
    if (tanks[d]->contains(x)) return static_cast<int>(d);
  return -1;
}

// The FNPF coupling zone of an open end: the region [L_a, L_b] itself, weighted
// gamma = 1 - alpha_r (P20) so that the FNPF and the SPH blend alike (docs/design.md §4).
// The FNPF domain ends at L_b (io/case_checks.cpp), so the zone ends at its wall.
// With coupling.feedback_over: sph the zone goes on from L_b to x_far, where the weight
// is 0 (the FNPF relaxed toward the SPH alone).
static fnpf::RelaxationZone coupling_zone(const coupling::OpenEndGeometry& g, double beta, double tau,
                                          std::optional<double> x_far = {}) {
  fnpf::RelaxationZone rz;
  rz.x_min = std::min(g.x_open, x_far.value_or(g.x_fluid));
  rz.x_max = std::max(g.x_open, x_far.value_or(g.x_fluid));
  rz.kind = fnpf::ZoneKind::coupling;
  rz.beta = beta;
  rz.tau = tau;
  rz.interior_at_max = g.side < 0;  // the FNPF's own side: L_a
  rz.weight = [g](double x) { return 1.0 - g.alpha(x); };
  return rz;
}

// The FNPF tanks, one per domain (fnpf.domains)
static void build_tank_domains(Models& m, const io::Case& c) {
  const double h_max = c.max_depth(c.tank_x_min, c.tank_x_max);
  if (c.waves) m.theory = io::make_wave_theory(c, h_max);
  const auto& f = *c.fnpf;
  for (const auto& dom : f.domains) {
    fnpf::TankConfig tc;
    tc.x_min = dom.x_min;
    tc.x_max = dom.x_max;
    tc.nx = dom.nx;
    tc.nz = dom.nz;
    tc.periodic = dom.sides == io::Sides::periodic;
    tc.order = f.order;
    tc.clustered = f.sigma == io::SigmaSpacing::clustered;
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
    try {
      m.tanks.push_back(std::make_unique<fnpf::Tank>(
          tc, [cp](double x) { return -cp->bed(x); }, smoothing));
    } catch (const ParameterError& e) {  // the tank's parameters are the domain's keys
      const std::string key = fmt::format("fnpf.domains[{}]", m.tanks.size());
      std::vector<Diagnostic> d;
      for (const auto& p : e.problems()) d.push_back({"", 0, 0, key, p.message});
      throw InputError(std::move(d));
    }
  }
}

// An FNPF generation or absorption zone of the case (P20), in `tank`
static fnpf::RelaxationZone own_zone(const io::RelaxationZone& z, const fnpf::Tank& tank,
                                     const waves::WaveTheory* th, double tr) {
  fnpf::RelaxationZone rz;
  rz.x_min = z.x_min;
  rz.x_max = z.x_max;
  rz.kind = z.kind == io::ZoneType::generate ? fnpf::ZoneKind::generate : fnpf::ZoneKind::absorb;
  rz.beta = z.beta.value();  // defaults resolved by the case reader
  rz.tau = z.relaxation_time.value();
  // the interior is on the side away from the nearer end of the domain
  rz.interior_at_max =
      (z.x_min - tank.config().x_min) <= (tank.config().x_max - z.x_max);
  if (z.kind == io::ZoneType::generate) {
    rz.target = [th, tr](double x, double t, double& eta, double& phi) {
      const double r = waves::ramp(t, tr);
      const double e = th->eta(x, t);
      eta = r * e;
      phi = r * th->potential(x, e, t);
    };
  }
  return rz;
}

// The tanks' relaxation zones: the case's own, and a coupling zone per open end
static void add_relaxation_zones(Models& m, const io::Case& c) {
  const auto& f = *c.fnpf;
  // coupled: the open ends' geometry gives the coupling zones
  std::vector<coupling::OpenEndGeometry> ends;
  if (c.sph.present && c.coupling.present && c.coupling.source == io::FarField::fnpf)
    ends = open_layout(c).zones;
  std::vector<bool> end_has_zone(ends.size(), false);
  // coupling.feedback_over: sph, each zone's far end: the SPH's other end, or half-way
  // to the other region's fluid side; within the FNPF domain holding the region
  auto far_of = [&](std::size_t e) -> std::optional<double> {
    if (c.coupling.feedback_over != io::FeedbackOver::sph) return std::nullopt;
    const auto& g = ends[e];
    double x = g.side > 0 ? c.sph.x_max : c.sph.x_min;
    if (ends.size() == 2) x = 0.5 * (ends[0].x_fluid + ends[1].x_fluid);
    const int d = m.tank_of(0.5 * (g.x_open + g.x_fluid));
    if (d >= 0) x = std::clamp(x, m.tanks[d]->config().x_min, m.tanks[d]->config().x_max);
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
    const int d = m.tank_of(0.5 * (z.x_min + z.x_max));
    fnpf::Tank& tank = *m.tanks[d];
    if (z.kind == io::ZoneType::coupling) {
      const int e = end_of(z.x_min, z.x_max);
      if (e < 0)
        throw InputError(fmt::format("fnpf.relaxation_zones[{}]", zi),
                         fmt::format("coupling zone [{}, {}] is not one of coupling.regions: a "
                                     "coupling zone is a coupling region (and may be left out: "
                                     "each region makes its own)",
                                     z.x_min, z.x_max));
      end_has_zone[e] = true;
      tank.add_zone(coupling_zone(ends[e], z.beta.value(), z.relaxation_time.value(), far_of(e)));
      continue;
    }
    tank.add_zone(own_zone(z, tank, m.theory.get(), c.ramp_time));
  }
  for (std::size_t e = 0; e < ends.size(); ++e) {
    if (end_has_zone[e]) continue;
    const double xm = 0.5 * (ends[e].x_open + ends[e].x_fluid);
    const int d = m.tank_of(xm);
    if (d < 0)
      throw InputError("coupling.regions",
                       fmt::format("coupling region around x = {} m is not inside an FNPF domain", xm));
    m.tanks[d]->add_zone(coupling_zone(ends[e], c.coupling.beta, c.coupling.relaxation_time.value(), far_of(e)));
  }
}

// coupling.feedback_over: sph: an extended coupling zone must not run into the FNPF's own zones
static void check_extended_zones(const Models& m) {
  for (const auto& tank : m.tanks)
    for (const auto& a : tank->zones()) {
      if (a.kind != fnpf::ZoneKind::coupling) continue;
      for (const auto& b : tank->zones())
        if (&a != &b && b.kind != fnpf::ZoneKind::coupling && b.x_min < a.x_max - 1e-9 && b.x_max > a.x_min + 1e-9)
          throw InputError("coupling.feedback_over",
                           fmt::format("with feedback_over: sph the FNPF coupling zone covers "
                                       "[{}, {}] m, which the FNPF {} zone [{}, {}] overlaps; "
                                       "start that zone at or beyond {} m",
                                       a.x_min, a.x_max, fnpf::to_string(b.kind), b.x_min, b.x_max,
                                       b.x_min > a.x_min ? a.x_max : a.x_min));
    }
}

// The tanks' surface at t = 0 (initial.type)
static void set_initial_state(Models& m, const io::Case& c) {
  for (auto& tank : m.tanks) {
    const int nx = tank->grid().nx;
    std::vector<double> eta(nx, 0.0), phi(nx, 0.0);
    for (int i = 0; i < nx; ++i) {
      const double x = tank->grid().x(i);
      if (c.initial == io::Initial::waves) {
        eta[i] = m.theory->eta(x, 0.0);
        phi[i] = m.theory->potential(x, eta[i], 0.0);
      } else if (c.initial == io::Initial::standing_wave) {
        eta[i] = c.standing_amplitude * std::cos(2 * M_PI * x / c.standing_wavelength);
      }
    }
    tank->set_state(eta, phi);
  }
}

static void build_tanks(Models& m, const io::Case& c) {
  build_tank_domains(m, c);
  add_relaxation_zones(m, c);
  if (c.coupling.feedback_over == io::FeedbackOver::sph) check_extended_zones(m);
  set_initial_state(m, c);
}

// ---- 3D (fnpf3d::Tank3): a case whose FNPF domains give ny ----

int Models::tank3_of(double x, double y) const {
  const double e = 1e-12;
  for (std::size_t d = 0; d < tanks3.size(); ++d) {
    const auto& k = tanks3[d]->config();
    if (x >= k.x_min - e && x <= k.x_max + e && y >= k.y_min - e && y <= k.y_max + e) return static_cast<int>(d);
  }
  return -1;
}

static fnpf3d::Tank3Config tank3_config(const io::Case& c, const io::FnpfDomain& dom) {
  const auto& f = *c.fnpf;
  fnpf3d::Tank3Config tc;
  tc.x_min = dom.x_min, tc.x_max = dom.x_max, tc.nx = dom.nx;
  tc.y_min = dom.y_min, tc.y_max = dom.y_max, tc.ny = dom.ny;
  tc.nz = dom.nz;
  const auto side = [](io::Sides s) { return s == io::Sides::periodic ? fnpf3d::Side::periodic : fnpf3d::Side::wall; };
  tc.x_sides = side(dom.sides), tc.y_sides = side(dom.y_sides);
  tc.order = f.order;
  tc.clustered = f.sigma == io::SigmaSpacing::clustered;
  tc.stretch = f.sigma_stretch;
  tc.gravity = c.gravity;
  tc.solver = {f.tolerance, f.max_iterations, f.restart};
  return tc;
}

// The still-water depth h(x, y) of a 3D domain. The piecewise-linear bed (points) is
// smoothed along x as fnpf::Tank smooths it (a Gaussian of bathymetry.smoothing, default
// two cells, mirrored at walls), so that a channel over it is the 2D flume; the beds over
// (x, y) are taken as they are.
static std::function<double(double, double)> depth_3d(const io::Case& c, const fnpf3d::Tank3Config& tc) {
  const io::Case* cp = &c;
  if (!c.bathymetry || c.bathymetry->type != io::BedForm::points)
    return [cp](double x, double y) { return cp->depth_at(x, y); };
  const bool periodic = tc.x_sides == fnpf3d::Side::periodic;
  const int nx = tc.nx;
  const double dx = (tc.x_max - tc.x_min) / (periodic ? nx : nx - 1);
  const double sigma = c.bathymetry->smoothing > 0 ? c.bathymetry->smoothing : 2 * dx;
  std::vector<double> raw(nx), h(nx);
  for (int i = 0; i < nx; ++i) raw[i] = -c.bed(tc.x_min + i * dx);
  const int half = static_cast<int>(std::ceil(3.0 * sigma / dx));
  for (int i = 0; i < nx; ++i) {
    double sum = 0.0, ws = 0.0;
    for (int k = -half; k <= half; ++k) {
      const int q = std::clamp(fnpf3d::map_index(i + k, nx, periodic), 0, nx - 1);
      const double d = k * dx / sigma, wk = std::exp(-0.5 * d * d);
      sum += wk * raw[q];
      ws += wk;
    }
    h[i] = sum / ws;
  }
  // the tank samples the bed at its nodes x_min + i dx
  return [h, x0 = tc.x_min, dx](double x, double) {
    const long i = std::lround((x - x0) / dx);
    return h[std::clamp<long>(i, 0, static_cast<long>(h.size()) - 1)];
  };
}

// A generation or absorption zone of a 3D domain: across x over the domain's width, or
// across y (y_min, y_max: at a side wall) over [x_min, x_max]; the interior on the side
// away from the nearer end of the domain; generation toward the waves' theory turned to
// waves.direction
static fnpf3d::Zone3 zone3(const io::RelaxationZone& z, const fnpf3d::Tank3Config& tc, const waves::WaveTheory* th,
                           double theta, double ramp) {
  fnpf3d::Zone3 rz;
  rz.x_min = z.x_min, rz.x_max = z.x_max;
  rz.kind = z.kind == io::ZoneType::generate ? fnpf::ZoneKind::generate : fnpf::ZoneKind::absorb;
  rz.beta = z.beta.value();  // defaults resolved by the case reader
  rz.tau = z.relaxation_time.value();
  if (z.y_min && z.y_max) {
    rz.y_min = *z.y_min, rz.y_max = *z.y_max;
    rz.axis = fnpf3d::Axis::y;
    rz.interior_at_max = (rz.y_min - tc.y_min) <= (tc.y_max - rz.y_max);
  } else {
    rz.interior_at_max = (z.x_min - tc.x_min) <= (tc.x_max - z.x_max);
  }
  if (z.kind == io::ZoneType::generate) rz.target = fnpf3d::theory_target(*th, theta, ramp);
  return rz;
}

// The 3D domains' surface at t = 0 (initial.type): the waves' theory turned to
// waves.direction, or the standing wave A cos(2 pi x/L) cos(2 pi y/L_y)
static void set_initial_state3(Models& m, const io::Case& c, double theta) {
  for (auto& tank : m.tanks3) {
    const fnpf3d::Grid3& g = tank->grid();
    std::vector<double> eta(g.surface_nodes(), 0.0), phi(g.surface_nodes(), 0.0);
    const fnpf3d::SurfaceTarget3 wave =
        c.initial == io::Initial::waves ? fnpf3d::theory_target(*m.theory, theta, 0.0) : nullptr;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int n = j * g.nx + i;
        const double x = g.x(i), y = g.y(j);
        if (wave) wave(x, y, 0.0, eta[n], phi[n]);
        if (c.initial == io::Initial::standing_wave)
          eta[n] = c.standing_amplitude * std::cos(2 * M_PI * x / c.standing_wavelength) *
                   (c.standing_wavelength_y ? std::cos(2 * M_PI * y / *c.standing_wavelength_y) : 1.0);
      }
    tank->set_state(eta, phi);
  }
}

// The 3D FNPF domains (fnpf.domains with ny), their relaxation zones and their start
static void build_tanks3(Models& m, const io::Case& c) {
  if (c.waves) m.theory = io::make_wave_theory(c, c.max_depth_nodes());
  const auto& f = *c.fnpf;
  const double theta = c.wave_direction * M_PI / 180.0;
  for (std::size_t k = 0; k < f.domains.size(); ++k) {
    const fnpf3d::Tank3Config tc = tank3_config(c, f.domains[k]);
    try {
      m.tanks3.push_back(std::make_unique<fnpf3d::Tank3>(tc, depth_3d(c, tc)));
    } catch (const ParameterError& e) {  // the tank's parameters are the domain's keys
      std::vector<Diagnostic> d;
      for (const auto& p : e.problems()) d.push_back({"", 0, 0, fmt::format("fnpf.domains[{}]", k), p.message});
      throw InputError(std::move(d));
    }
  }
  for (std::size_t zi = 0; zi < f.relaxation_zones.size(); ++zi) {
    const auto& z = f.relaxation_zones[zi];
    const bool along_y = z.y_min && z.y_max;
    const double xm = 0.5 * (z.x_min + z.x_max), ym = along_y ? 0.5 * (*z.y_min + *z.y_max) : 0.0;
    const auto holds = [&](const fnpf3d::Tank3& t) {  // (a full-width zone: the domain that holds its x)
      const auto& k = t.config();
      return xm >= k.x_min && xm <= k.x_max && (!along_y || (ym >= k.y_min && ym <= k.y_max));
    };
    const auto tank = std::find_if(m.tanks3.begin(), m.tanks3.end(), [&](const auto& t) { return holds(*t); });
    if (tank == m.tanks3.end())
      throw InputError(fmt::format("fnpf.relaxation_zones[{}]", zi), "the zone lies inside no FNPF domain");
    try {
      (*tank)->add_zone(zone3(z, (*tank)->config(), m.theory.get(), theta, c.ramp_time));
    } catch (const ParameterError& e) {
      throw InputError(fmt::format("fnpf.relaxation_zones[{}]", zi), e.problems().front().message);
    }
  }
  set_initial_state3(m, c, theta);
}

void assemble_into(Models& m, const io::Case& c) {
  if (c.three_d()) {  // FNPF only (io/case_checks.cpp)
    build_tanks3(m, c);
    return;
  }
  const bool coupled = c.sph.present && c.fnpf;
  if (c.sph.present && c.fnpf && !(c.coupling.present && c.coupling.source == io::FarField::fnpf))
    throw InputError("coupling.source", "a case with both fnpf: and sph: sections couples them: "
                                        "add coupling: {source: fnpf, regions: [...]}");
  if (c.fnpf) build_tanks(m, c);
  if (!c.sph.present) {
    if (!c.fnpf) throw InputError("fnpf", "nothing to run: add an fnpf: section");
    return;
  }
  if (c.waves && !m.theory)
    m.theory = io::make_wave_theory(c, c.max_depth(c.sph.x_min, c.sph.x_max));
  if (!c.coupling.present) {
    m.flume = std::make_unique<sph::Flume>(flume_config(c, m.theory.get()));
    return;
  }
  const coupling::OpenLayout layout = open_layout(c);
  m.flume = std::make_unique<sph::Flume>(flume_config(c, m.theory.get()), layout.ends);
  if (!coupled) {
    m.open = attach_open_boundaries(c, *m.flume, layout, analytic_far_field(c, io::generation_depth(c)));
    return;
  }
  std::vector<fnpf::Tank*> mtanks;
  for (auto& k : m.tanks) mtanks.push_back(k.get());
  if (c.initial != io::Initial::still)
    throw InputError("initial.type", "a coupled run starts from still water (initial: {type: "
                                     "still}); the waves come in through the generation zone");
  m.far = std::make_shared<coupling::FnpfFarField>(mtanks);
  const double fnpf_dt = c.fnpf->time_step_seconds ? *c.fnpf->time_step_seconds : 0.0;
  const double smoothing = c.coupling.feedback_smoothing.value_or(c.sph.h_over_dx * c.sph.dx);
  const auto kind = feedback_of(c.coupling.feedback);
  m.open = attach_open_boundaries(c, *m.flume, layout, m.far);
  m.two_way = std::make_unique<coupling::TwoWayCoupling>(*m.flume, *m.open, mtanks, m.far, fnpf_dt,
                                                       smoothing, kind);  // records t = 0
  for (auto& k : m.tanks)
    for (std::size_t z = 0; z < k->zones().size(); ++z)
      if (k->zones()[z].kind == fnpf::ZoneKind::coupling) m.two_way->feedback().add_zone(*k, z, *m.flume);
}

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

void distribute_strips(Models& m, const io::Case& c, const Communicator& comm) {
  // mpirun -np N: the SPH's strips, one per rank (main.cpp refuses the cases they do not
  // carry). Each open end's open zone and interface fits stay on one rank; the strips
  // exchange after the open boundaries' update; the FNPF runs on every rank, from the same
  // feedback (docs/parallel.md).
  if (comm.size() > 1 && m.flume) {
    std::vector<std::array<double, 2>> keep_out;
    const bool open_ends = m.open && !m.open->empty();
    const double halo = m.flume->keep_out_margin();
    if (open_ends) {
      const double dx = c.sph.dx;
      // an end's open zone, the fits at its interface (a Gaussian support, 3h, into the
      // relaxation zone) and the margin; the relaxation zone beyond may be cut
      // (OpenEnd::relax reads its columns over all ranks)
      for (const auto& e : m.open->ends()) {
        const auto& g = e->geometry();
        const double reach = g.open_width() + 3.0 * m.flume->solver().config().h() + 4.0 * dx + halo;
        keep_out.push_back(g.side > 0 ? std::array<double, 2>{g.x_outer, g.x_outer + reach}
                                      : std::array<double, 2>{g.x_outer - reach, g.x_outer});
      }
      m.open->set_ranks(&comm);
    }
    m.flume->distribute(comm, c.sph.balance_every, c.sph.balance_relaxation, keep_out, !open_ends);
    check_strips(*m.flume->decomposition(), c);
  }
}

}  // namespace hywave

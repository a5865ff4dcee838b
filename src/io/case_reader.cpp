// io::read_case: YAML case file -> Case (docs/design.md §5). Reads every section with a
// MapReader (which reports wrong types, bad choices, missing and unknown keys), then
// runs the cross-section checks of case_checks.cpp, and throws one InputError that
// lists every problem found.
#include <fmt/format.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <vector>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "core/archive.hpp"
#include "io/case.hpp"
#include "io/case_checks.hpp"
#include "io/case_overrides.hpp"
#include "io/yaml_reader.hpp"
#include "fnpf3d/shoals.hpp"

namespace hywave::io {

namespace {

// bathymetry.points: the piecewise-linear bed, x strictly increasing, below still water;
// water_depth its deepest point (the default) or equal to it
void read_bed_points(MapReader& r, MapReader& b, Case& c, Bathymetry& bt, bool depth_given) {
  Reader& rd = r.reader();
  const std::string pts = b.path("points");
  if (!b.pairs("points", bt.points, true)) return;
  bool ok = true;
  if (bt.points.size() < 2) {
    b.error("points", fmt::format("needs at least 2 points [x, z], got {}", bt.points.size()));
    ok = false;
  }
  for (std::size_t i = 0; i < bt.points.size(); ++i) {
    const auto& p = bt.points[i];
    if (i > 0 && p[0] <= bt.points[i - 1][0]) {
      rd.error(index_path(pts, i),
               fmt::format("bathymetry x must be strictly increasing: x = {} follows x = {}",
                           p[0], bt.points[i - 1][0]));
      ok = false;
    }
    if (p[1] >= 0.0) {
      rd.error(index_path(pts, i),
               fmt::format("bed point at or above still water: z = {} at x = {}; the bed "
                           "must lie below z = 0 (z is up, still water at 0)", p[1], p[0]));
      ok = false;
    }
  }
  if (!ok) return;
  double deepest = 0.0;
  for (const auto& p : bt.points) deepest = std::max(deepest, -p[1]);
  if (!depth_given) {
    if (rd.clean("water_depth")) c.water_depth = deepest;
  } else if (std::abs(c.water_depth - deepest) > 1e-9 * deepest) {
    r.error("water_depth",
            fmt::format("water_depth {} differs from the deepest bathymetry point ({}); "
                        "omit water_depth (it defaults to that depth) or make them agree",
                        c.water_depth, deepest));
  }
}

// One line of a bed grid file: three numbers x, y, z separated by commas (or blanks)
bool grid_row(const std::string& line, std::array<double, 3>& v) {
  std::string t = line;
  std::replace(t.begin(), t.end(), ',', ' ');
  std::istringstream in(t);
  std::string extra;
  if (!(in >> v[0] >> v[1] >> v[2]) || (in >> extra)) return false;
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The file of bathymetry.grid: rows x, y, z (a header line and '#' comments allowed) that
// form a full regular grid; "" when it does, else what is wrong
std::string read_bed_grid(const std::string& path, BedGrid& g, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fmt::format("cannot open the bed grid file {}: {}", path, std::strerror(errno));
  std::ostringstream all;
  all << in.rdbuf();
  text = all.str();
  if (text.size() > kMaxBedGridBytes)
    return fmt::format("the bed grid file {} is {} bytes, over the limit of {}", path, text.size(), kMaxBedGridBytes);
  std::vector<std::array<double, 3>> rows;
  std::istringstream lines(text);
  std::string line;
  bool header = false;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    std::array<double, 3> v{};
    if (grid_row(line, v)) {
      if (v[2] >= 0.0)
        return fmt::format("{}:{}: bed elevation z = {} at (x, y) = ({}, {}) is at or above still water; "
                           "z is the bed's elevation, negative below z = 0", path, n, v[2], v[0], v[1]);
      rows.push_back(v);
    } else if (!rows.empty() || header) {
      return fmt::format("{}:{}: expected three numbers x, y, z, got '{}'", path, n, line);
    } else {
      header = true;  // the column names
    }
  }
  for (int a = 0; a < 2; ++a) {
    std::vector<double>& axis = a == 0 ? g.x : g.y;
    for (const auto& v : rows) axis.push_back(v[a]);
    std::sort(axis.begin(), axis.end());
    axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
  }
  const std::size_t nx = g.x.size(), ny = g.y.size();
  if (nx < 2 || ny < 2)
    return fmt::format("the bed grid file {} has {} distinct x and {} distinct y: a grid needs at least 2 "
                       "of each", path, nx, ny);
  g.z.assign(nx * ny, std::nan(""));
  for (const auto& v : rows) {
    const std::size_t i = std::lower_bound(g.x.begin(), g.x.end(), v[0]) - g.x.begin();
    const std::size_t j = std::lower_bound(g.y.begin(), g.y.end(), v[1]) - g.y.begin();
    if (!std::isnan(g.z[j * nx + i]))
      return fmt::format("the bed grid file {} gives the point (x, y) = ({}, {}) twice", path, v[0], v[1]);
    g.z[j * nx + i] = v[2];
  }
  if (rows.size() != nx * ny)
    return fmt::format("the bed grid file {} has {} points, and its {} distinct x and {} distinct y need "
                       "{} for a full regular grid: scattered points are not read; give z at every "
                       "(x, y) of a regular grid", path, rows.size(), nx, ny, nx * ny);
  return "";
}

// A file key's path: relative ones are to the case file's folder
std::string beside_case(const std::string& case_file, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (std::filesystem::path(case_file).parent_path() / p).string();
}

void read_depth_and_bed(MapReader& r, Case& c, std::string& grid_text) {
  bool depth_given = false;
  if (r.number("water_depth", c.water_depth)) {
    if (c.water_depth <= 0.0) {
      r.error("water_depth", fmt::format("must be > 0, got {} (a positive depth: the bed lies "
                                         "at z = -water_depth)", c.water_depth));
    } else {
      depth_given = true;
    }
  }
  auto b = r.map("bathymetry");
  if (!b) {
    if (!r.has("water_depth") && !r.has("bathymetry"))
      r.error("water_depth", "missing required key 'water_depth' (the depth of a flat bed; or "
                             "give bathymetry: {points: [[x, z], ...]})");
    return;
  }
  Bathymetry bt;
  b->choice("type", bt.type, false, "bathymetry type");
  if (b->number("smoothing", bt.smoothing, Bounds::ge(0)) && bt.type != BedForm::points)
    b->error("smoothing", fmt::format("smoothing is the piecewise-linear bed's (type points); a {} bed "
                                      "is sampled at the grid nodes as it is: remove it", bt.type));
  if (bt.type == BedForm::points) read_bed_points(r, *b, c, bt, depth_given);
  if (bt.type == BedForm::grid && b->text("file", bt.grid.file, true)) {
    const std::string path = beside_case(c.file, bt.grid.file);
    const std::string problem = read_bed_grid(path, bt.grid, grid_text);
    if (!problem.empty()) b->error("file", problem);
  }
  c.bathymetry = bt;
}

// The deepest still water at a 3D case's FNPF nodes: water_depth's default over a bed
// over (x, y), or what a given water_depth must equal
void resolve_depth_3d(MapReader& r, Case& c) {
  if (!c.three_d() || !c.bathymetry || c.bathymetry->type == BedForm::points) return;
  Reader& rd = r.reader();
  if (!rd.clean("bathymetry") || !rd.clean("fnpf.domains") || !rd.clean("water_depth")) return;
  const double deepest = c.max_depth_nodes();
  if (!(deepest > 0.0)) return;  // (a dry node: the checks report it)
  if (!r.has("water_depth"))
    c.water_depth = deepest;
  else if (std::abs(c.water_depth - deepest) > 1e-9 * deepest)
    r.error("water_depth", fmt::format("water_depth {} differs from the deepest still water of the {} bed at "
                                       "the FNPF nodes ({}); omit water_depth (it defaults to that depth) or "
                                       "make them agree",
                                       c.water_depth, c.bathymetry->type, deepest));
}

void read_time(MapReader& r, Case& c) {
  auto t = r.map("time", true);
  if (!t) return;
  t->number("end", c.t_end, Bounds::gt(0), true);
  t->number_or("dt", c.dt, "auto", Bounds::gt(0));
  t->number("cfl", c.cfl, Bounds::in(0, 1, true, false));
}

void read_initial(MapReader& r, Case& c) {
  auto i = r.map("initial");
  if (!i) return;
  i->choice("type", c.initial, false, "initial type");
  const bool standing = c.initial == Initial::standing_wave;
  i->number("amplitude", c.standing_amplitude, Bounds::gt(0), standing);
  i->number("wavelength", c.standing_wavelength, Bounds::gt(0), standing);
  i->number("wavelength_y", c.standing_wavelength_y, Bounds::gt(0));
  // water_column (dam break): still water up to z = 0 only for x <= x_max, dry beyond
  i->number("x_max", c.column_x_max, {}, c.initial == Initial::water_column);
}

void read_waves(MapReader& r, Case& c) {
  auto w = r.map("waves");
  if (!w) return;
  waves::WaveParams p;
  std::string type = waves::to_string(p.type);
  w->choice("type", type, {"linear", "stokes2", "stream_function", "jonswap"}, false,
            "wave type");
  for (auto t : {waves::WaveType::linear, waves::WaveType::stokes2, waves::WaveType::stream_function,
                 waves::WaveType::jonswap})
    if (type == waves::to_string(t)) p.type = t;
  const bool regular = p.type != waves::WaveType::jonswap;
  w->number("height", p.height, Bounds::gt(0), regular);
  w->number("period", p.period, Bounds::gt(0), regular);
  w->number("x_ref", p.x_ref);
  w->number("direction", c.wave_direction, Bounds::in(-360, 360));
  w->number("ramp_time", c.ramp_time, Bounds::ge(0));
  w->integer("order", p.order, Bounds::in(1, 64));
  w->number("current", p.current);
  w->number("hs", p.hs, Bounds::gt(0), !regular);
  w->number("tp", p.tp, Bounds::gt(0), !regular);
  w->number("gamma", p.gamma, Bounds::ge(1));
  long long seed = static_cast<long long>(p.seed);
  if (w->integer("seed", seed, Bounds::ge(0))) p.seed = static_cast<unsigned long long>(seed);
  w->integer("components", p.components, Bounds::ge(1));
  const bool fmin = w->number("f_min", p.f_min_factor, Bounds::gt(0));
  const bool fmax = w->number("f_max", p.f_max_factor, Bounds::gt(0));
  if ((fmin || fmax) && p.f_max_factor <= p.f_min_factor)
    w->error(fmax ? "f_max" : "f_min",
             fmt::format("the band needs f_min < f_max (multiples of 1/tp), got f_min = {}, "
                         "f_max = {}", p.f_min_factor, p.f_max_factor));
  c.waves = p;
}

void read_fnpf(MapReader& r, Case& c) {
  auto fn = r.map("fnpf");
  if (!fn) return;
  FnpfSettings f;
  for (auto& d : fn->maps("domains", "{x_min, x_max, nx, nz, sides}", true)) {
    FnpfDomain dom;
    d.number("x_min", dom.x_min, {}, true);
    d.number("x_max", dom.x_max, {}, true);
    d.integer("nx", dom.nx, {}, true);
    d.integer("nz", dom.nz, {}, true);
    d.choice("sides", dom.sides, false, "sides condition");
    // 3D: ny makes the domain (x, y); y_min, y_max then required
    const bool three_d = d.has("ny") || d.has("y_min") || d.has("y_max") || d.has("y_sides");
    d.integer("ny", dom.ny, Bounds::ge(1), three_d);
    d.number("y_min", dom.y_min, {}, three_d);
    d.number("y_max", dom.y_max, {}, three_d);
    d.choice("y_sides", dom.y_sides, false, "sides condition");
    f.domains.push_back(dom);
  }
  const YAML::Node dn = fn->get("domains");
  if (dn.IsDefined() && (dn.IsNull() || (dn.IsSequence() && dn.size() == 0)))
    fn->error("domains", "needs at least one domain {x_min, x_max, nx, nz}");
  if (fn->integer("order", f.order, Bounds::in(2, 10)) && f.order % 2 != 0)
    fn->error("order", fmt::format("must be even (2, 4, 6, 8 or 10), got {}", f.order));
  fn->choice("sigma", f.sigma, false, "sigma spacing");
  fn->number("sigma_stretch", f.sigma_stretch, Bounds::ge(0));
  for (auto& z : fn->maps("relaxation_zones", "{x_min, x_max, kind}")) {
    RelaxationZone zone;
    z.number("x_min", zone.x_min, {}, true);
    z.number("x_max", zone.x_max, {}, true);
    z.number("y_min", zone.y_min, {}, z.has("y_max"));
    z.number("y_max", zone.y_max, {}, z.has("y_min"));
    z.choice("kind", zone.kind, true, "kind");
    z.number("beta", zone.beta, Bounds::gt(0));
    z.number("relaxation_time", zone.relaxation_time, Bounds::ge(0));
    f.relaxation_zones.push_back(zone);
  }
  if (auto s = fn->map("solver")) {
    s->number("tolerance", f.tolerance, Bounds::gt(0));
    s->integer("max_iterations", f.max_iterations, Bounds::ge(1));
    s->integer("restart", f.restart, Bounds::in(1, 60));
  }
  fn->number_or("time_step", f.time_step_seconds, "same", Bounds::gt(0));
  fn->number("courant", f.courant, Bounds::gt(0));
  if (auto flt = fn->map("filter")) {
    flt->integer("every", f.filter_every, Bounds::ge(0));
    const bool hw = flt->integer("half_width", f.filter_half_width, Bounds::ge(1));
    const bool ord = flt->integer("order", f.filter_order, Bounds::ge(0));
    const Reader& rd = fn->reader();
    if ((hw || ord) && rd.clean(flt->path("half_width")) && rd.clean(flt->path("order")) &&
        f.filter_order >= 2 * f.filter_half_width + 1)
      flt->error(ord ? "order" : "half_width",
                 fmt::format("the Savitzky-Golay order must be < 2 half_width + 1 = {} (the "
                             "window), got order {}",
                             2 * f.filter_half_width + 1, f.filter_order));
  }
  c.fnpf = f;
}

void read_interval(MapReader& m, std::array<double, 2>& out) {
  m.number("x_min", out[0], {}, true);
  m.number("x_max", out[1], {}, true);
}

void read_sph(MapReader& r, Case& c) {
  auto s = r.map("sph");
  if (!s) return;
  SphSettings& p = c.sph;
  p.present = true;
  s->number("x_min", p.x_min, {}, true);
  s->number("x_max", p.x_max, {}, true);
  s->number("dx", p.dx, Bounds::gt(0), true);
  s->number("h_over_dx", p.h_over_dx, Bounds::gt(0));
  s->choice("kernel", p.kernel, false, "kernel");
  s->choice("scheme", p.scheme, false, "time-stepping scheme");
  s->number("cfl_advection", p.cfl_advection, Bounds::in(0, 0.5, true, false));
  s->number("cfl_acoustic", p.cfl_acoustic, Bounds::in(0, 1, true, false));
  s->number_or("reference_speed", p.reference_speed, "auto", Bounds::gt(0));
  s->choice("ghost_interpolation", p.ghost_interpolation, false, "ghost interpolation");
  s->choice("surface_reading", p.surface_reading, false, "surface reading");
  s->number_or("c0", p.c0, "auto", Bounds::gt(0));
  s->number("delta", p.delta, Bounds::ge(0));
  {
    double a = 0.0;
    if (s->number("alpha", a, Bounds::ge(0))) p.alpha = a;
  }
  s->choice("viscosity", p.viscosity, false, "viscosity");
  s->number("riemann_limiter", p.riemann_limiter, Bounds::gt(0));
  s->number("settle_time", p.settle_time, Bounds::ge(0));
  s->number("settle_damping_time", p.settle_damping_time, Bounds::gt(0));
  s->integer("balance_every", p.balance_every, Bounds::ge(0));
  s->number("balance_relaxation", p.balance_relaxation, Bounds::in(0, 1, true, false));
  for (auto& z : s->maps("damping_zones", "{x_min, x_max}")) {
    std::array<double, 2> iv{0.0, 0.0};
    read_interval(z, iv);
    p.damping_zones.push_back(iv);
  }
  if (auto w = s->map("wave_maker")) {
    p.wave_maker = true;
    w->choice("type", p.wave_maker_type, false, "wave maker type");
    w->number("x", p.wave_maker_x);
    w->integer("order", p.wave_maker_order, Bounds::in(1, 2));
  }
}

void read_coupling(MapReader& r, Case& c) {
  auto m = r.map("coupling");
  if (!m) return;
  CouplingSettings& p = c.coupling;
  p.present = true;
  m->choice("source", p.source, false, "coupling source");
  m->number("current", p.current);
  for (auto& z : m->maps("regions", "{x_min, x_max}", true)) {
    std::array<double, 2> iv{0.0, 0.0};
    read_interval(z, iv);
    p.regions.push_back(iv);
  }
  const YAML::Node rn = m->get("regions");
  if (rn.IsDefined() && (rn.IsNull() || (rn.IsSequence() && rn.size() == 0)))
    m->error("regions", "needs at least one coupling region {x_min, x_max}");
  m->number("beta", p.beta, Bounds::gt(0));
  m->number("ramp_time", p.ramp_time, Bounds::ge(0));
  m->number("feedback_smoothing", p.feedback_smoothing, Bounds::ge(0));
  m->number("relaxation_time", p.relaxation_time, Bounds::ge(0));
  m->choice("feedback", p.feedback, false, "feedback");
  m->choice("feedback_over", p.feedback_over, false, "feedback extent");
  m->choice("open_fit", p.open_fit, false, "open-boundary fit");
  m->choice("open_inflow", p.open_inflow, false, "open-boundary inflow");
  m->flag("relax_w", p.relax_w);
  m->flag("surface_particles", p.surface_particles);
  m->flag("return_current", p.return_current);
  m->number_or("return_current_window", p.return_current_window, "auto", Bounds::gt(0));
}

void read_points(MapReader& r, Case& c) {
  for (auto& g : r.maps("gauges", "{name, x}")) {
    Gauge gauge;
    g.text("name", gauge.name, true);
    g.number("x", gauge.x, {}, true);
    g.number("y", gauge.y);
    c.gauges.push_back(gauge);
  }
  for (auto& p : r.maps("probes", "{name, x, z}")) {
    Probe probe;
    p.text("name", probe.name, true);
    p.number("x", probe.x, {}, true);
    p.number("z", probe.z, {}, true);
    c.probes.push_back(probe);
  }
  for (auto& b : r.maps("structures", "{name, polygon: [[x, z], ...]}")) {
    Structure st;
    b.text("name", st.name, true);
    b.pairs("polygon", st.polygon, true);
    c.structures.push_back(st);
  }
  for (auto& m : r.maps("chambers", "{name, x_min, x_max, ceiling, pto: {type, ...}}")) {
    Chamber ch;
    m.text("name", ch.name, true);
    m.number("x_min", ch.x_min, {}, true);
    m.number("x_max", ch.x_max, {}, true);
    m.number("ceiling", ch.ceiling, {}, true);
    m.integer("samples", ch.samples, Bounds::in(1, 1000));
    m.number("filter_time", ch.filter_time, Bounds::ge(0));
    if (auto p = m.map("pto", true)) {
      p->choice("type", ch.pto, true, "power take-off");
      p->number("pressure", ch.pressure, {}, ch.pto == ChamberPto::constant);
      p->number("ramp_time", ch.ramp_time, Bounds::ge(0));
      p->number("coefficient", ch.coefficient, Bounds::ge(0), ch.pto == ChamberPto::linear);
      p->number("opening_ratio", ch.opening_ratio, Bounds::gt(0), ch.pto == ChamberPto::quadratic);
      p->number("discharge_coefficient", ch.discharge_coefficient, Bounds::gt(0));
      // a key of another type's law is a mistake, not a setting that does nothing
      const std::vector<std::pair<std::string, ChamberPto>> own = {
          {"pressure", ChamberPto::constant}, {"ramp_time", ChamberPto::constant},
          {"coefficient", ChamberPto::linear}, {"opening_ratio", ChamberPto::quadratic},
          {"discharge_coefficient", ChamberPto::quadratic}};
      for (const auto& [key, type] : own)
        if (ch.pto != type && p->has(key))
          p->error(key, fmt::format("'{}' belongs to a {} pto, and this one is {}: remove it, or set "
                                    "pto.type: {}",
                                    key, word_of(type), word_of(ch.pto), word_of(type)));
    }
    if (auto a = m.map("air")) {
      a->flag("compressible", ch.compressible);
      a->number("p_atm", ch.p_atm, Bounds::gt(0));
      a->number("gamma", ch.gamma, Bounds::gt(0));
      if (ch.compressible && ch.pto == ChamberPto::linear && !(ch.coefficient > 0.0))
        a->error("compressible", "compressible air with a linear pto needs pto.coefficient > 0 "
                                 "(K = 0 leaves the chamber open): set it, or pto.type: open");
      if (ch.compressible && ch.pto != ChamberPto::linear && ch.pto != ChamberPto::quadratic)
        a->error("compressible", "compressible air needs a linear or quadratic pto (a " + std::string(word_of(ch.pto)) +
                                     " pto fixes the pressure): set pto.type or air.compressible: false");
    }
    c.chambers.push_back(ch);
  }
  if (auto o = r.map("output")) {
    o->number("gauges_every", c.gauges_every, Bounds::gt(0));
    o->number("fields_every", c.fields_every, Bounds::ge(0));
    o->choice("fields_format", c.fields_format, false, "fields format");
    o->choice("fields_precision", c.fields_precision, false, "fields precision");
    o->number("progress_every", c.progress_every, Bounds::gt(0));
    o->number("checkpoint_every", c.checkpoint_every, Bounds::ge(0));
    o->number("checkpoint_wall", c.checkpoint_wall, Bounds::ge(0));
    o->flag("budget", c.budget);
    if (c.budget && !c.sph.present)
      o->error("budget", "the budget is the SPH's right-hand side: the case has no sph section");
    if (auto w = o->map("budget_window")) {
      std::array<double, 2> iv{0.0, 0.0};
      read_interval(*w, iv);
      if (!(iv[1] > iv[0])) w->error("x_max", "the budget window needs x_max > x_min");
      c.budget_window = iv;
    }
  }
}

// ---------------------------------------------------------------- bodies

// A plain finite number written as text: 1, -0.5, +2, 1.0e-8
std::optional<double> finite_number(std::string s) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}
std::optional<double> finite_scalar(const YAML::Node& n) {
  return n.IsScalar() ? finite_number(n.Scalar()) : std::nullopt;
}

// `key: [a, b]`, two finite numbers (`form` names them in the message: "[x, z]")
bool read_two(MapReader& m, const std::string& key, std::array<double, 2>& out, bool required,
              const std::string& form) {
  const YAML::Node n = m.get(key);
  if (!n.IsDefined()) {
    if (required) m.missing(key);
    return false;
  }
  std::optional<double> a, b;
  if (n.IsSequence() && n.size() == 2) a = finite_scalar(n[0]), b = finite_scalar(n[1]);
  if (!a || !b) {
    m.error(key, fmt::format("expected {} (two finite numbers), got {}", form, describe(n)));
    return false;
  }
  out = {*a, *b};
  return true;
}

// The degrees of freedom (x, z, theta) a motion lets the equations of motion move
// (prescribed: none; its kinematics move it)
std::array<bool, 3> moving_dofs(BodyMotion m) {
  switch (m) {
    case BodyMotion::free: return {true, true, true};
    case BodyMotion::heave: return {false, true, false};
    case BodyMotion::surge: return {true, false, false};
    case BodyMotion::pitch:
    case BodyMotion::hinge: return {false, false, true};
    case BodyMotion::prescribed: break;
  }
  return {false, false, false};
}

// The rows (t, x, z, theta) of a prescribed motion's file: comma or blank separated, '#'
// comments, blank lines and one header line skipped (sph::parse_motion_table's form);
// at least two rows, t increasing. "" when it reads, else what is wrong
std::string read_motion_table(const std::string& path, std::vector<std::array<double, 4>>& rows,
                              std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fmt::format("cannot open the motion file {}: {}", path, std::strerror(errno));
  std::ostringstream all;
  all << in.rdbuf();
  text = all.str();
  if (text.size() > kMaxMotionTableBytes)
    return fmt::format("the motion file {} is {} bytes, over the limit of {}", path, text.size(), kMaxMotionTableBytes);
  std::istringstream lines(text);
  std::string line;
  bool header_allowed = true;
  for (int n = 1; std::getline(lines, line); ++n) {
    std::string t = line.substr(0, line.find('#'));
    std::replace_if(t.begin(), t.end(), [](char ch) { return ch == ',' || ch == '\t' || ch == '\r'; }, ' ');
    std::istringstream fields(t);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    std::array<double, 4> v{};
    bool numeric = f.size() == 4;
    for (std::size_t k = 0; numeric && k < 4; ++k) {
      const auto x = finite_number(f[k]);
      numeric = x.has_value();
      if (x) v[k] = *x;
    }
    const bool first_numeric = finite_number(f[0]).has_value();
    if (!numeric && header_allowed && !first_numeric) {
      header_allowed = false;  // the column names
      continue;
    }
    header_allowed = false;
    if (!numeric)
      return fmt::format("{}:{}: expected 4 finite numbers t, x, z, theta (comma or space separated), got '{}'",
                         path, n, line);
    if (!rows.empty() && !(v[0] > rows.back()[0]))
      return fmt::format("{}:{}: t = {} follows t = {}: t must increase from row to row (sort the rows by "
                         "time, without repeats)", path, n, v[0], rows.back()[0]);
    rows.push_back(v);
  }
  if (rows.size() < 2)
    return fmt::format("the motion file {} has {} row(s) of t, x, z, theta: it needs at least 2", path, rows.size());
  return "";
}

// motion.x, z, theta of a prescribed motion: lists of {amplitude, period, phase}
void read_harmonics(MapReader& m, const std::string& key, std::vector<BodyHarmonic>& out) {
  for (auto& h : m.maps(key, "{amplitude, period, phase}")) {
    BodyHarmonic a;
    h.number("amplitude", a.amplitude, {}, true);
    h.number("period", a.period, Bounds::gt(0), true);
    h.number("phase", a.phase);
    out.push_back(a);
  }
}

// motion: {type: prescribed, x, z, theta} or {type: prescribed, file}
void read_prescribed(MapReader& m, Body& body, const std::string& case_file, std::string& file_texts) {
  read_harmonics(m, "x", body.prescribed_x);
  read_harmonics(m, "z", body.prescribed_z);
  read_harmonics(m, "theta", body.prescribed_theta);
  const bool harmonics = m.has("x") || m.has("z") || m.has("theta");
  if (m.has("file") && harmonics) {
    m.error("file", "a prescribed motion is harmonics (x, z, theta) or a file of t, x, z, theta rows, not "
                    "both: remove one");
    return;
  }
  if (!m.has("file") && !harmonics) {
    m.error("type", "a prescribed motion needs its kinematics: harmonics x, z, theta "
                    "([{amplitude, period, phase}]) or a file of t, x, z, theta rows");
    return;
  }
  if (!m.text("file", body.motion_file)) return;
  std::string text;
  const std::string problem = read_motion_table(beside_case(case_file, body.motion_file), body.motion_table, text);
  if (!problem.empty()) m.error("file", problem);
  file_texts += text;
}

// motion: free | heave | surge | pitch, or a map {type, ...}: {type: hinge, x, z},
// {type: prescribed, x, z, theta} or {type: prescribed, file}
void read_body_motion(MapReader& b, Body& body, const std::string& case_file, std::string& file_texts) {
  const YAML::Node n = b.get("motion");
  if (!n.IsMap()) {
    if (!b.choice("motion", body.motion, true, "body motion")) return;
    if (body.motion == BodyMotion::hinge || body.motion == BodyMotion::prescribed)
      b.error("motion", body.motion == BodyMotion::hinge
                            ? "a hinge turns about a fixed point: motion: {type: hinge, x: .., z: ..}"
                            : "a prescribed motion needs its kinematics: motion: {type: prescribed, x: "
                              "[{amplitude, period, phase}], z: [...], theta: [...]} or {type: prescribed, file: m.csv}");
    return;
  }
  auto m = b.map("motion");
  if (!m || !m->choice("type", body.motion, true, "body motion")) return;
  if (body.motion == BodyMotion::hinge) {
    m->number("x", body.hinge[0], {}, true);
    m->number("z", body.hinge[1], {}, true);
  } else if (body.motion == BodyMotion::prescribed) {
    read_prescribed(*m, body, case_file, file_texts);
  }
  // a key of another motion's is a mistake, not a setting that does nothing
  const bool hinge = body.motion == BodyMotion::hinge, prescribed = body.motion == BodyMotion::prescribed;
  for (const char* key : {"x", "z", "theta", "file"}) {
    const bool own = prescribed || (hinge && (key[0] == 'x' || key[0] == 'z'));
    if (!own && m->has(key))
      m->error(key, fmt::format("'{}' is not a key of a {} motion (hinge: x, z; prescribed: x, z, theta or "
                                "file): remove it, or set motion.type",
                                key, body.motion));
  }
}

// limits: {x, z, theta}, each [min, max], on the motion's own degrees of freedom; the
// start displacement within them
void read_body_limits(MapReader& b, Body& body) {
  auto l = b.map("limits");
  if (!l) return;
  if (body.motion == BodyMotion::prescribed) {
    b.error("limits", "a prescribed motion's range is its kinematics' extremes (the checks sweep them): "
                      "remove limits");
    for (const char* key : {"x", "z", "theta"}) (void)l->has(key);  // (known keys, not reported again)
    return;
  }
  const std::array<bool, 3> moving = moving_dofs(body.motion);
  std::optional<std::array<double, 2>>* out[3] = {&body.limit_x, &body.limit_z, &body.limit_theta};
  const char* keys[3] = {"x", "z", "theta"};
  for (int k = 0; k < 3; ++k) {
    std::array<double, 2> v{};
    if (!read_two(*l, keys[k], v, false, "[min, max]")) continue;
    if (!moving[k]) {
      l->error(keys[k], fmt::format("a {} motion holds {} fixed: remove this limit", body.motion, keys[k]));
    } else if (v[1] < v[0]) {
      l->error(keys[k], fmt::format("[min, max] = [{}, {}]: min must be <= max", v[0], v[1]));
    } else if (body.initial_displacement[k] < v[0] || body.initial_displacement[k] > v[1]) {
      l->error(keys[k], fmt::format("the start displacement initial.{} = {} lies outside [{}, {}]: widen the "
                                    "limits or move the start", keys[k], body.initial_displacement[k], v[0], v[1]));
    } else {
      *out[k] = v;
    }
  }
}

// pto, initial, added_mass: the motion's degrees of freedom
void read_body_dofs(MapReader& b, Body& body) {
  if (auto p = b.map("pto")) {
    body.pto = true;
    if (body.motion == BodyMotion::free || body.motion == BodyMotion::prescribed)
      b.error("pto", fmt::format("a linear PTO acts on one degree of freedom, and a {} motion has {}: use "
                                 "heave, surge, pitch or hinge, or remove pto", body.motion,
                                 body.motion == BodyMotion::free ? "three" : "none (its kinematics are given)"));
    p->number("damping", body.pto_damping, Bounds::ge(0));
    p->number("stiffness", body.pto_stiffness, Bounds::ge(0));
  }
  if (auto i = b.map("initial")) {
    const std::array<bool, 3> moving = moving_dofs(body.motion);
    const char* keys[6] = {"x", "z", "theta", "u", "w", "omega"};
    for (int k = 0; k < 6; ++k) {
      double& v = k < 3 ? body.initial_displacement[k] : body.initial_velocity[k - 3];
      if (i->number(keys[k], v) && v != 0.0 && !moving[k % 3])
        i->error(keys[k], fmt::format("a {} motion holds {} fixed: remove initial.{}{}", body.motion,
                                      keys[k % 3], keys[k],
                                      body.motion == BodyMotion::prescribed ? " (the kinematics start it)" : ""));
    }
  }
  const YAML::Node a = b.get("added_mass");
  if (a.IsScalar()) {
    std::string word;
    body.added_mass_auto = b.choice("added_mass", word, {"auto"}, false, "added mass (auto or {surge, heave, pitch})");
  } else if (auto m = b.map("added_mass")) {
    m->number("surge", body.added_mass[0], Bounds::ge(0));
    m->number("heave", body.added_mass[1], Bounds::ge(0));
    m->number("pitch", body.added_mass[2], Bounds::ge(0));
  }
}

// One body: its name, outline, mass properties, motion, PTO, moorings and limits
Body read_body(MapReader& b, const std::string& case_file, std::string& file_texts) {
  Body body;
  b.text("name", body.name, true);
  b.pairs("polygon", body.polygon, true);
  b.number("density", body.density, Bounds::gt(0));
  b.number("mass", body.mass, Bounds::gt(0));
  if (b.has("density") && b.has("mass"))
    b.error("mass", "density and mass are both given: give one of them (mass = density x the polygon's area)");
  else if (!b.has("density") && !b.has("mass"))
    b.error("density", "missing: a body needs density [kg/m^3] or mass [kg per metre width]");
  b.number("inertia", body.inertia, Bounds::gt(0));
  std::array<double, 2> cg{};
  if (read_two(b, "centre_of_gravity", cg, false, "[x, z]")) body.centre_of_gravity = cg;
  read_body_motion(b, body, case_file, file_texts);
  if (b.reader().clean(b.path("motion"))) {  // (the degrees of freedom are the motion's)
    read_body_dofs(b, body);
    read_body_limits(b, body);
  } else {
    for (const char* key : {"pto", "initial", "added_mass", "limits"}) (void)b.has(key);
  }
  for (auto& m : b.maps("moorings", "{anchor: [x, z], fairlead: [x, z], stiffness, rest_length}")) {
    BodyMooring line;
    read_two(m, "anchor", line.anchor, true, "[x, z]");
    read_two(m, "fairlead", line.fairlead, true, "[x, z]");
    m.number("stiffness", line.stiffness, Bounds::ge(0), true);
    m.number("rest_length", line.rest_length, Bounds::ge(0), true);
    body.moorings.push_back(line);
  }
  return body;
}

void read_bodies(MapReader& r, Case& c, std::string& file_texts) {
  for (auto& b : r.maps("bodies", "{name, polygon, density or mass, motion, ...}"))
    c.bodies.push_back(read_body(b, c.file, file_texts));
}

// grid_text: the files the case names (bathymetry.file, bodies[].motion.file), part of the
// physics' hash
void read_sections(Reader& rd, Case& c, std::string& grid_text) {
  MapReader r = rd.root();
  if (r.text("name", c.name, true) && c.name.empty()) r.error("name", "must not be empty");
  r.number("gravity", c.gravity, Bounds::gt(0));
  r.number("density", c.rho0, Bounds::gt(0));
  read_depth_and_bed(r, c, grid_text);
  if (auto t = r.map("tank", true)) {
    t->number("x_min", c.tank_x_min, {}, true);
    t->number("x_max", c.tank_x_max, {}, true);
  }
  read_time(r, c);
  read_initial(r, c);
  read_waves(r, c);
  read_fnpf(r, c);
  read_sph(r, c);
  read_coupling(r, c);
  read_points(r, c);
  read_bodies(r, c, grid_text);
  resolve_depth_3d(r, c);
}

[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& msg) {
  throw InputError(std::vector<Diagnostic>{Diagnostic{file, line, column, "", msg}});
}

}  // namespace

double BedGrid::at(double xp, double yp) const {
  // the cell holding the point (clamped to the grid), then bilinear
  const auto cell = [](const std::vector<double>& a, double v, double& s) {
    const double c = std::clamp(v, a.front(), a.back());
    std::size_t i = std::upper_bound(a.begin(), a.end(), c) - a.begin();
    i = std::clamp<std::size_t>(i, 1, a.size() - 1) - 1;
    s = (c - a[i]) / (a[i + 1] - a[i]);
    return i;
  };
  if (x.size() < 2 || y.size() < 2 || z.size() != x.size() * y.size()) return std::nan("");
  double sx = 0.0, sy = 0.0;
  const std::size_t i = cell(x, xp, sx), j = cell(y, yp, sy), n = x.size();
  return (1 - sy) * ((1 - sx) * z[j * n + i] + sx * z[j * n + i + 1]) +
         sy * ((1 - sx) * z[(j + 1) * n + i] + sx * z[(j + 1) * n + i + 1]);
}

double Case::depth_at(double x, double y) const {
  if (!bathymetry) return water_depth;
  switch (bathymetry->type) {
    case BedForm::whalin_shoal: return fnpf3d::whalin_depth(x, y);
    case BedForm::berkhoff_shoal: return fnpf3d::berkhoff_depth(x, y);
    case BedForm::grid: return -bathymetry->grid.at(x, y);
    case BedForm::points: break;
  }
  return -bed(x);
}

double Case::max_depth_nodes() const {
  double h = 0.0;
  if (!fnpf) return h;
  for (const auto& d : fnpf->domains) {
    if (d.nx < 2 || d.ny < 1) continue;
    const double dx = (d.x_max - d.x_min) / (d.sides == Sides::periodic ? d.nx : d.nx - 1);
    const double dy = d.ny > 1 ? (d.y_max - d.y_min) / (d.y_sides == Sides::periodic ? d.ny : d.ny - 1) : 0.0;
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) h = std::max(h, depth_at(d.x_min + i * dx, d.y_min + j * dy));
  }
  return h;
}

double Case::bed(double x) const {
  if (bathymetry && bathymetry->type != BedForm::points) return -depth_at(x, 0.0);
  if (!bathymetry || bathymetry->points.empty()) return -water_depth;
  const auto& p = bathymetry->points;
  if (x <= p.front()[0]) return p.front()[1];
  if (x >= p.back()[0]) return p.back()[1];
  const auto it = std::upper_bound(p.begin(), p.end(), x,
                                   [](double v, const std::array<double, 2>& q) { return v < q[0]; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  const double s = (x - a[0]) / (b[0] - a[0]);
  return a[1] + s * (b[1] - a[1]);
}

double Case::max_depth(double x0, double x1) const {
  double h = std::max(-bed(x0), -bed(x1));
  if (bathymetry)
    for (const auto& p : bathymetry->points)
      if (p[0] > x0 && p[0] < x1) h = std::max(h, -p[1]);
  return h;
}

namespace {
// Defaults that depend on other keys (documented in docs/case-format.md).
void resolve_relaxation_defaults(Case& c) {
  const double T = c.waves ? (c.waves->type == waves::WaveType::jonswap ? c.waves->tp : c.waves->period) : 0.0;
  // coupling zones: a relaxation at the rate (1 - gamma)/tau, tau = T/10 (docs/theory.md:
  // gamma once per step slaved the FNPF surface to the SPH's within a few steps over the
  // whole zone, and the two models rang against each other at 2 omega)
  if (!c.coupling.relaxation_time) c.coupling.relaxation_time = T > 0 ? 0.1 * T : 0.2;
  if (!c.coupling.return_current_window)
    c.coupling.return_current_window =
        T > 0 ? (c.waves->type == waves::WaveType::jonswap ? 5.0 * T : T) : 10.0;
  if (!c.fnpf) return;
  for (auto& z : c.fnpf->relaxation_zones) {
    const bool absorb = z.kind == ZoneType::absorb;
    if (!z.beta) z.beta = absorb ? 2.0 : 3.5;
    if (!z.relaxation_time)
      z.relaxation_time = absorb ? (T > 0 ? 0.1 * T : 0.2)
                                 : (z.kind == ZoneType::coupling ? *c.coupling.relaxation_time : 0.0);
  }
}
}  // namespace

// A node as text with its maps' keys sorted: the same case whatever the order of its keys
static void canonical(const YAML::Node& n, std::string& out) {
  if (n.IsMap()) {
    // (each value's text taken while its iterator is current: the iterator's nodes alias)
    std::vector<std::pair<std::string, std::string>> kv;
    for (const auto& it : n) {
      std::string v;
      canonical(it.second, v);
      kv.emplace_back(it.first.as<std::string>(), std::move(v));
    }
    std::sort(kv.begin(), kv.end());
    out += "{";
    for (const auto& [k, v] : kv) out += k + ":" + v + ",";
    out += "}";
  } else if (n.IsSequence()) {
    out += "[";
    for (const auto& v : n) {
      canonical(v, out);
      out += ",";
    }
    out += "]";
  } else if (n.IsScalar()) {
    out += std::to_string(n.Scalar().size()) + "'" + n.Scalar();
  } else {
    out += "~";
  }
}

// The case as it runs (after the overrides), less what may change between a run and its
// resumption: time.end (raised to go on) and output.checkpoint_*, output.progress_every and
// output.fields_format and fields_precision (the fields in another form).
static std::uint64_t physics_hash(const YAML::Node& root) {
  YAML::Node r = YAML::Clone(root);
  if (r["time"] && r["time"].IsMap()) r["time"].remove("end");
  if (r["output"] && r["output"].IsMap())
    for (const char* k : {"checkpoint_every", "checkpoint_wall", "progress_every", "fields_format", "fields_precision"})
      r["output"].remove(k);
  for (const char* k : {"time", "output"})  // (a section of only those keys: as if not given)
    if (r[k] && r[k].IsMap() && r[k].size() == 0) r.remove(k);
  std::string text;
  canonical(r, text);
  return fnv1a64(text);
}

Case read_case_text(const std::string& text, const std::string& file,
                    const std::vector<Override>& overrides) {
  YAML::Node root;
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1)
      fail(file, docs[1].Mark().line + 1, docs[1].Mark().column + 1,
           "a second YAML document (after '---'): a case file is one document; remove the "
           "separator and merge or delete what follows it");
    if (!docs.empty()) root = docs.front();
  } catch (const YAML::Exception& e) {
    const bool located = !e.mark.is_null();
    fail(file, located ? e.mark.line + 1 : 0, located ? e.mark.column + 1 : 0,
         "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) {
    if (overrides.empty()) fail(file, 0, 0, "the case file is empty");
    root = YAML::Node(YAML::NodeType::Map);
  }
  if (!root.IsMap())
    fail(file, root.Mark().line + 1, root.Mark().column + 1,
         fmt::format("the case file must be a map of keys (name:, tank:, time:, fnpf:, ...), "
                     "got {}", describe(root)));

  std::vector<Diagnostic> diags;
  const auto set_paths = apply_overrides(root, overrides, diags);
  Reader reader(file, root);
  Case c;
  c.file = file;
  std::string grid_text;  // bathymetry.grid's and the bodies' motion files: part of the physics' hash
  try {
    read_sections(reader, c, grid_text);
    check_case(reader, c);
    reader.report_unknown_keys();
  } catch (const YAML::Exception& e) {  // not expected: the reader converts nothing by throwing
    reader.error(e.mark, "", "cannot read the case: " + e.msg);
  }
  auto& found = reader.diagnostics();
  attribute_to_overrides(found, set_paths);
  diags.insert(diags.end(), found.begin(), found.end());
  if (diags.empty()) {
    resolve_relaxation_defaults(c);
    c.physics_hash = physics_hash(root);
    if (!grid_text.empty()) c.physics_hash = fnv1a64(grid_text.data(), grid_text.size(), c.physics_hash);
    return c;
  }
  // File order; command-line and unlocated problems last.
  std::stable_sort(diags.begin(), diags.end(), [](const Diagnostic& a, const Diagnostic& b) {
    const auto rank = [](const Diagnostic& d) {
      return std::make_tuple(d.file == "--set" ? 1 : 0, d.line > 0 ? 0 : 1, d.line, d.column);
    };
    return rank(a) < rank(b);
  });
  throw InputError(std::move(diags));
}

Case read_case(const std::string& path, const std::vector<Override>& overrides) {
  // a regular file of at most kMaxCaseFileBytes: a FIFO with no writer would block, and
  // /dev/zero would fill the memory
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    fail(path, 0, 0, fmt::format("cannot open the case file: {}", std::strerror(errno)));
  if (S_ISDIR(st.st_mode)) fail(path, 0, 0, "is a directory, not a case file: give the path of a .yaml file");
  if (!S_ISREG(st.st_mode))
    fail(path, 0, 0, "is not a regular file (a FIFO, a device or a socket): give the path of a .yaml file");
  if (st.st_size > static_cast<off_t>(kMaxCaseFileBytes))
    fail(path, 0, 0, fmt::format("the case file is {} bytes, over the limit of {} bytes (docs/case-format.md): "
                                 "a case is a few kB; tables belong in the files it names",
                                 static_cast<long long>(st.st_size), kMaxCaseFileBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, 0, fmt::format("cannot open the case file: {}", std::strerror(errno)));
  std::string text(kMaxCaseFileBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail(path, 0, 0, "cannot read the case file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxCaseFileBytes)  // (grown since the stat)
    fail(path, 0, 0, fmt::format("the case file is over the limit of {} bytes", kMaxCaseFileBytes));
  return read_case_text(text, path, overrides);
}

}  // namespace hywave::io

#include "io/case_checks.hpp"

#include <fmt/format.h>

#include <array>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.hpp"
#include "io/polygon.hpp"
#include "waves/wave_theory.hpp"

namespace hywave::io {

namespace {

struct Span {
  double lo = 0.0, hi = 0.0;
};

std::string show(const Span& s) { return fmt::format("[{}, {}]", s.lo, s.hi); }

std::string show_all(const std::vector<Span>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + show(x);
  return s;
}

// ---------------------------------------------------------------- a body's swept extent

// The convex hull of points, counter-clockwise, without collinear points (Andrew's
// monotone chain)
polygon::Polygon convex_hull(polygon::Polygon pts) {
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  polygon::Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // the lower chain
    while (k >= 2 && polygon::cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // the upper chain
    while (k >= lower && polygon::cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);  // (the last point is the first)
  return h;
}

// The centroid of a counter-clockwise polygon: r_c = sum c_i (r_i + r_{i+1}) / (6 A),
// c_i = x_i z_{i+1} - x_{i+1} z_i (Green's theorem), the points taken from the first
// (no cancellation far from the origin)
polygon::Point centroid(const polygon::Polygon& p) {
  double a2 = 0.0, cx = 0.0, cz = 0.0;
  const polygon::Point o = p[0];
  for (std::size_t k = 0; k < p.size(); ++k) {
    const polygon::Point& a = p[k];
    const polygon::Point& b = p[(k + 1) % p.size()];
    const double ax = a[0] - o[0], az = a[1] - o[1], bx = b[0] - o[0], bz = b[1] - o[1];
    const double ck = ax * bz - bx * az;
    a2 += ck, cx += ck * (ax + bx), cz += ck * (az + bz);
  }
  return {o[0] + cx / (3.0 * a2), o[1] + cz / (3.0 * a2)};
}

// The range [lo, hi] of the cg's displacement x, z and of theta over a body's motion: a
// prescribed one's extremes (harmonics: -sum |a| to sum |a|, the bound a sum of sines of
// different periods comes to; a table: its rows, linear between them, held beyond), else the
// limits, or the t = 0 and start poses; 0 on a fixed degree of freedom
std::array<std::array<double, 2>, 3> motion_range(const Body& b) {
  std::array<std::array<double, 2>, 3> r{};
  if (b.motion == BodyMotion::prescribed) {
    const std::vector<BodyHarmonic>* h[3] = {&b.prescribed_x, &b.prescribed_z, &b.prescribed_theta};
    for (int k = 0; k < 3; ++k) {
      double a = 0.0;
      for (const auto& m : *h[k]) a += std::abs(m.amplitude);
      r[k] = {-a, a};
      for (const auto& row : b.motion_table)
        r[k] = {std::min(r[k][0], row[k + 1]), std::max(r[k][1], row[k + 1])};
    }
    return r;
  }
  const std::optional<std::array<double, 2>>* lim[3] = {&b.limit_x, &b.limit_z, &b.limit_theta};
  for (int k = 0; k < 3; ++k) {
    const double s = b.initial_displacement[k];
    r[k] = lim[k]->value_or(std::array<double, 2>{std::min(0.0, s), std::max(0.0, s)});
  }
  return r;
}

// The convex hull of the polygon over every pose of the motion's range: the cg displaced
// to the range's corners (the hull of a convex polygon's translates over a box is its
// Minkowski sum with the box), turned about the cg (about the hinge for a hinge) by theta
// sampled so finely that the hull's chords miss the points' arcs by at most dx/100:
// r dtheta^2 / 8 <= dx / 100, r the farthest point from the centre of rotation.
//   r(t) = c + d + R(theta) (p0 - c),  R(theta) = [cos  sin; -sin  cos]  (x, z)
polygon::Polygon swept_hull(const Body& b, double dx) {
  const polygon::Point cg0 = b.centre_of_gravity.value_or(centroid(b.polygon));
  const polygon::Point c = b.motion == BodyMotion::hinge ? b.hinge : cg0;
  const auto r = motion_range(b);
  double radius = 0.0;
  for (const auto& q : b.polygon) radius = std::max(radius, std::hypot(q[0] - c[0], q[1] - c[1]));
  const double span = std::min(r[2][1] - r[2][0], 2.0 * M_PI);
  const double step = std::sqrt(8.0 * 0.01 * dx / std::max(radius, 1e-12));
  const int n = span > 0 ? std::min(4096, static_cast<int>(std::ceil(span / step))) : 0;
  polygon::Polygon pts;
  for (int i = 0; i <= n; ++i) {
    const double th = r[2][0] + (n > 0 ? span * i / n : 0.0), cs = std::cos(th), sn = std::sin(th);
    for (double ddx : {r[0][0], r[0][1]})
      for (double ddz : {r[1][0], r[1][1]})
        for (const auto& q : b.polygon) {
          const double px = q[0] - c[0], pz = q[1] - c[1];
          pts.push_back({c[0] + ddx + cs * px + sn * pz, c[1] + ddz - sn * px + cs * pz});
        }
  }
  return convex_hull(std::move(pts));
}

class Checker {
 public:
  Checker(Reader& rd, const Case& c) : rd_(rd), c_(c) {
    const double len = std::max({1.0, std::abs(c.tank_x_min), std::abs(c.tank_x_max)});
    eps_ = 1e-9 * len;
  }

  void run() {
    tank();
    bathymetry();
    fnpf();
    dimensions();
    sph();
    coupling();
    structures();
    structure_pairs();
    chambers();
    bodies();
    points("gauges", "gauge", c_.gauges.size(), [&](std::size_t i) { return c_.gauges[i].name; },
           [&](std::size_t i) { return c_.gauges[i].x; });
    points("probes", "probe", c_.probes.size(), [&](std::size_t i) { return c_.probes[i].name; },
           [&](std::size_t i) { return c_.probes[i].x; });
    probe_depths();
    points_in_solids();
    needs();
    wave_theory();
    name();
    overlapping_domains();
    counts();
  }

 private:
  bool present(const std::string& key) const { return rd_.find(key).IsDefined(); }
  bool clean(const std::string& key) const { return rd_.clean(key); }
  bool inside(const Span& in, const Span& out) const {
    return in.lo >= out.lo - eps_ && in.hi <= out.hi + eps_;
  }
  bool contains(const Span& s, double x) const { return x >= s.lo - eps_ && x <= s.hi + eps_; }

  // A span x_min < x_max read from `path`; false (and reported) when empty or reversed.
  bool valid_span(const std::string& path, const Span& s, const std::string& what) {
    if (!clean(path)) return false;
    if (s.hi <= s.lo) {
      rd_.error(path + ".x_max",
                fmt::format("{} x_max must be > x_min = {}, got {}", what, s.lo, s.hi));
      return false;
    }
    return true;
  }

  void tank() {
    tank_ok_ = present("tank") &&
               valid_span("tank", {c_.tank_x_min, c_.tank_x_max}, "the tank's");
    tank_ = {c_.tank_x_min, c_.tank_x_max};
  }

  void bathymetry() {
    if (!c_.bathymetry || !clean("bathymetry") || !tank_ok_) return;
    const auto& p = c_.bathymetry->points;
    if (p.size() < 2) return;
    const Span cover{p.front()[0], p.back()[0]};
    if (!inside(tank_, cover))
      rd_.error("bathymetry.points",
                fmt::format("the bathymetry covers x in {} but the tank spans {}; give bed "
                            "points over the whole tank", show(cover), show(tank_)));
  }

  void fnpf() {
    if (!c_.fnpf) return;
    const auto& f = *c_.fnpf;
    const bool order_ok = clean("fnpf.order");
    domains_ok_ = clean("fnpf.domains");
    for (std::size_t i = 0; i < f.domains.size(); ++i) {
      const auto& d = f.domains[i];
      const std::string p = index_path("fnpf.domains", i);
      const Span s{d.x_min, d.x_max};
      if (clean(p + ".x_min") && clean(p + ".x_max")) {
        if (!valid_span(p, s, "an FNPF domain's")) {
          domains_ok_ = false;
        } else if (tank_ok_ && !inside(s, tank_)) {
          rd_.error(p, fmt::format("FNPF domain {} lies outside the tank {}", show(s), show(tank_)));
          domains_ok_ = false;
        } else {
          domains_.push_back(s);
          domains_y_.push_back(domain_y(p, d, f.order, order_ok));
        }
      } else {
        domains_ok_ = false;
      }
      if (order_ok && clean(p + ".nx") && d.nx < f.order + 1)
        rd_.error(p + ".nx", fmt::format("too few grid points for the order-{} stencil: need "
                                         "nx ≥ {}, got {}", f.order, f.order + 1, d.nx));
      if (clean(p + ".nz") && d.nz < 3)
        rd_.error(p + ".nz", fmt::format("too few sigma levels: need nz ≥ 3, got {}", d.nz));
    }
    std::vector<std::tuple<std::size_t, Span, Span>> zones;
    for (std::size_t j = 0; j < f.relaxation_zones.size(); ++j) {
      const auto& z = f.relaxation_zones[j];
      const std::string p = index_path("fnpf.relaxation_zones", j);
      const Span s{z.x_min, z.x_max};
      if (!valid_span(p, s, "a relaxation zone's")) continue;
      // a zone without y_min, y_max spans the domain's width
      const bool along_y = z.y_min && z.y_max;
      const Span sy = along_y ? Span{*z.y_min, *z.y_max} : Span{-INFINITY, INFINITY};
      if (along_y && clean(p + ".y_min") && clean(p + ".y_max") && !(sy.hi > sy.lo)) {
        rd_.error(p + ".y_max", fmt::format("a relaxation zone's y_max must be > y_min = {}, got {}", sy.lo, sy.hi));
        continue;
      }
      if (domains_ok_) {
        bool in_one = false;
        for (std::size_t k = 0; k < domains_.size(); ++k)
          in_one |= inside(s, domains_[k]) && (!along_y || inside(sy, domains_y_[k]));
        if (!in_one)
          rd_.error(p, fmt::format("relaxation zone {}{} does not lie inside an FNPF domain ({}); "
                                   "a zone must lie inside one domain",
                                   show(s), along_y ? " x " + show(sy) : "", show_all(domains_)));
      }
      for (const auto& [k, o, oy] : zones) {
        if (std::min(s.hi, o.hi) - std::max(s.lo, o.lo) > eps_ &&
            std::min(sy.hi, oy.hi) - std::max(sy.lo, oy.lo) > eps_) {
          rd_.error(p, fmt::format("relaxation zone {} overlaps fnpf.relaxation_zones[{}] {}{}",
                                   show(s), k, show(o),
                                   along_y || std::isfinite(oy.lo) ? " (where their y ranges meet)" : ""));
          break;
        }
      }
      zones.emplace_back(j, s, sy);
      if (clean(p + ".kind") && z.kind == ZoneType::generate && !present("waves"))
        rd_.error(p + ".kind", "a generate zone needs a waves: section (the incident wave)");
      if (clean(p + ".kind") && z.kind == ZoneType::coupling && !present("coupling") && !case_3d())
        rd_.error(p + ".kind", "a coupling zone needs a coupling: section (and sph:)");
      // a coupling zone's weight is 1 - alpha_r of its SPH open end (P20): coupling.beta
      if (clean(p + ".kind") && z.kind == ZoneType::coupling && present(p + ".beta"))
        rd_.error(p + ".beta", "a coupling zone's weight is that of the SPH's open end, 1 - alpha_r "
                               "(P20): set its exponent with coupling.beta, not here");
    }
    if (present("fnpf.time_step") && !present("sph"))
      rd_.error("fnpf.time_step", "fnpf.time_step is the FNPF's own step beside the SPH's in a "
                                  "coupled run; an FNPF-only run steps at time.dt (or its "
                                  "fnpf.courant when dt: auto)");
  }

  // A 3D domain's y extent (fnpf.domains[i].y_min, y_max, ny): valid and with room for the
  // stencil; 2D: the whole line
  Span domain_y(const std::string& p, const FnpfDomain& d, int order, bool order_ok) {
    if (d.ny <= 0) return {-INFINITY, INFINITY};
    const Span s{d.y_min, d.y_max};
    if (clean(p + ".y_min") && clean(p + ".y_max") && !(s.hi > s.lo)) {
      rd_.error(p + ".y_max", fmt::format("an FNPF domain's y_max must be > y_min = {}, got {}", s.lo, s.hi));
      domains_ok_ = false;
    }
    if (order_ok && clean(p + ".ny") && d.ny < order + 1)
      rd_.error(p + ".ny", fmt::format("too few grid points in y for the order-{} stencil: need ny ≥ {}, got {} "
                                       "(or lower fnpf.order)", order, order + 1, d.ny));
    return s;
  }

  // 2D (x-z) or 3D (x-y-z, fnpf.domains[].ny): every domain alike, the 3D case FNPF-only,
  // the keys of one refused in the other
  void dimensions() {
    if (!c_.fnpf || c_.fnpf->domains.empty()) return refuse_in_2d();
    const std::size_t n = c_.fnpf->domains.size();
    std::size_t first3 = n;
    for (std::size_t i = 0; i < n && first3 == n; ++i)
      if (domain_3d(i)) first3 = i;
    if (first3 == n) return refuse_in_2d();
    for (std::size_t i = 0; i < n; ++i)
      if (!domain_3d(i))
        rd_.error(index_path("fnpf.domains", i),
                  fmt::format("fnpf.domains[{}] gives ny (a 3D domain) and this one does not: a case's domains "
                              "are all 2D (x, z) or all 3D (x, y, z); give it y_min, y_max and ny, or remove "
                              "them from the others",
                              first3));
    refuse_in_3d();
  }

  // A domain the file makes 3D: it gives ny or another of the y keys (the reader reports a
  // missing one)
  bool domain_3d(std::size_t i) const {
    const std::string p = index_path("fnpf.domains", i);
    return present(p + ".ny") || present(p + ".y_min") || present(p + ".y_max") || present(p + ".y_sides");
  }
  bool case_3d() const {
    for (std::size_t i = 0; c_.fnpf && i < c_.fnpf->domains.size(); ++i)
      if (domain_3d(i)) return true;
    return false;
  }

  void refuse_in_3d() {
    const auto refuse = [&](const std::string& key, const std::string& what) {
      if (present(key))
        rd_.error(key, fmt::format("{}: a 3D case (fnpf.domains[].ny) runs the FNPF alone; remove '{}', or "
                                   "make the case 2D (drop y_min, y_max and ny from fnpf.domains)",
                                   what, key));
    };
    refuse("sph", "the SPH near field is two-dimensional (x, z)");
    refuse("coupling", "coupling joins the 2D SPH to the FNPF");
    refuse("structures", "structures stand in the SPH domain");
    refuse("chambers", "chambers hold the air over SPH water");
    refuse("bodies", "bodies move in the SPH's water");
    refuse("probes", "probes sample p, u, w in the x-z plane (use gauges, at (x, y))");
    refuse("fnpf.filter", "the 3D FNPF has no Savitzky-Golay filter");
    if (clean("initial.type") && c_.initial == Initial::water_column)
      rd_.error("initial.type", "water_column is the SPH's dam break: a 3D case has no SPH; use still, waves "
                                "or standing_wave");
    for (std::size_t j = 0; j < c_.fnpf->relaxation_zones.size(); ++j) {
      const std::string p = index_path("fnpf.relaxation_zones", j);
      if (clean(p + ".kind") && c_.fnpf->relaxation_zones[j].kind == ZoneType::coupling)
        rd_.error(p + ".kind", "a coupling zone receives the SPH: a 3D case has none; use generate or absorb");
    }
    gauges_3d();
    bed_grid_covers();
  }

  // bathymetry.grid holds every node of every domain (it is held constant beyond its edges
  // only to read it, not to extend it)
  void bed_grid_covers() {
    if (!c_.bathymetry || c_.bathymetry->type != BedForm::grid || !clean("bathymetry") || !domains_ok_) return;
    const BedGrid& g = c_.bathymetry->grid;
    const Span gx{g.x.front(), g.x.back()}, gy{g.y.front(), g.y.back()};
    for (std::size_t k = 0; k < domains_.size(); ++k)
      if (!inside(domains_[k], gx) || !inside(domains_y_[k], gy)) {
        rd_.error("bathymetry.file",
                  fmt::format("the bed grid covers x in {}, y in {}, and FNPF domain {} spans x in {}, y in {}: "
                              "give bed points over the whole domain", show(gx), show(gy), k,
                              show(domains_[k]), show(domains_y_[k])));
        return;
      }
  }

  // Gauges of a 3D case: at (x, y), inside one domain
  void gauges_3d() {
    for (std::size_t i = 0; i < c_.gauges.size(); ++i) {
      const std::string p = index_path("gauges", i);
      const auto& g = c_.gauges[i];
      if (!present(p + ".y")) {
        rd_.error(p, fmt::format("gauge '{}' needs y in a 3D case: the domains span y in {}; add y: to it",
                                 g.name, domains_y_.empty() ? std::string("[y_min, y_max]") : show(domains_y_.front())));
        continue;
      }
      if (!domains_ok_ || !clean(p + ".x") || !clean(p + ".y")) continue;
      bool in_x = false, in_xy = false;
      for (std::size_t k = 0; k < domains_.size(); ++k) {
        in_x |= contains(domains_[k], g.x);
        in_xy |= contains(domains_[k], g.x) && contains(domains_y_[k], g.y);
      }
      if (in_x && !in_xy)
        rd_.error(p + ".y", fmt::format("gauge '{}' at (x, y) = ({}, {}) is outside every FNPF domain's y range "
                                        "(domain 0: y in {})",
                                        g.name, g.x, g.y, show(domains_y_.front())));
    }
  }

  // The keys that only a 3D case has, in a 2D one
  void refuse_in_2d() {
    const std::string make3d = "make the case 3D (fnpf.domains[].y_min, y_max, ny)";
    if (present("waves.direction") && clean("waves.direction") && c_.wave_direction != 0.0)
      rd_.error("waves.direction", fmt::format("a 2D case's waves travel along x (direction 0), got {} degrees: "
                                               "remove it, or {}", c_.wave_direction, make3d));
    if (c_.bathymetry && clean("bathymetry.type") && c_.bathymetry->type != BedForm::points)
      rd_.error("bathymetry.type", fmt::format("a {} bed varies in (x, y): give a 2D case's bed as points, or {}",
                                               c_.bathymetry->type, make3d));
    for (std::size_t i = 0; i < c_.gauges.size(); ++i) {
      const std::string p = index_path("gauges", i) + ".y";
      if (present(p) && clean(p) && c_.gauges[i].y != 0.0)
        rd_.error(p, fmt::format("gauge '{}' at y = {}: a 2D case lies in the x-z plane (y = 0); remove y, or {}",
                                 c_.gauges[i].name, c_.gauges[i].y, make3d));
    }
    for (std::size_t j = 0; c_.fnpf && j < c_.fnpf->relaxation_zones.size(); ++j) {
      const std::string p = index_path("fnpf.relaxation_zones", j);
      if (present(p + ".y_min") || present(p + ".y_max"))
        rd_.error(present(p + ".y_min") ? p + ".y_min" : p + ".y_max",
                  "a zone along y (y_min, y_max) lies at a side wall of a 3D domain: remove it, or " + make3d);
    }
    if (present("initial.wavelength_y"))
      rd_.error("initial.wavelength_y", "a standing wave's y wavelength needs a 3D case: remove it, or " + make3d);
  }

  void sph() {
    if (!c_.sph.present || case_3d()) return;  // (refused in 3D: refuse_in_3d)
    const auto& s = c_.sph;
    const Span d{s.x_min, s.x_max};
    if (!clean("sph.x_min") || !clean("sph.x_max")) return;
    if (!valid_span("sph", d, "the SPH domain's")) return;
    if (tank_ok_ && !inside(d, tank_)) {
      rd_.error("sph", fmt::format("the SPH domain {} lies outside the tank {}", show(d), show(tank_)));
      return;
    }
    sph_ok_ = true;
    sph_ = d;
    // the particle lattice starts dx/2 from x_min: unless the length is a whole number of
    // dx, the last column stands off the right wall (and the water there rushes into the
    // gap). Not where that wall starts dry (dam break) or the right end is open.
    const double tol = 1e-9 * std::max(1.0, d.hi - d.lo);
    const bool right_open = c_.coupling.present &&
        std::any_of(c_.coupling.regions.begin(), c_.coupling.regions.end(),
                    [&](const auto& r) { return std::abs(r[1] - d.hi) <= tol; });
    const bool right_wet = !(c_.initial == Initial::water_column && c_.column_x_max < d.hi - s.dx);
    // the lattice's rows start dx/2 above the deepest bed: unless that depth is a whole
    // number of dx, the top row is not dx/2 below z = 0 and the SPH still-water level is off
    // by up to dx/2 (the demo at dx = 0.04 in 0.66 m stood 2 cm high)
    if (clean("sph.dx") && s.dx > 0 && clean("water_depth") && clean("bathymetry")) {
      const double depth = c_.max_depth(d.lo, d.hi), n = depth / s.dx;
      const long nr = std::max(1L, std::lround(n));
      if (depth > 0 && std::abs(n - static_cast<double>(nr)) > 1e-6 * std::max(1.0, n))
        rd_.error("sph.dx", fmt::format("the still-water depth {} m over the SPH domain is {:.4f} "
                                        "particle spacings dx = {}: it must be a whole number of "
                                        "them, or the SPH's still-water level is off by up to "
                                        "dx/2; use dx = {:.6g}",
                                        depth, n, s.dx, depth / nr));
    }
    if (clean("sph.dx") && s.dx > 0 && !right_open && right_wet) {
      const double n = (d.hi - d.lo) / s.dx;
      const long nr = std::max(1L, std::lround(n));
      if (std::abs(n - static_cast<double>(nr)) > 1e-6 * std::max(1.0, n))
        rd_.error("sph.dx", fmt::format("the SPH domain {} is {} m long, {:.4f} particle spacings "
                                        "dx = {}: it must be a whole number of them (the particles "
                                        "next to a wall stand dx/2 off it); use dx = {:.6g} or "
                                        "sph.x_max = {:.6g}",
                                        show(d), d.hi - d.lo, n, s.dx, (d.hi - d.lo) / nr,
                                        d.lo + nr * s.dx));
    }
    for (std::size_t i = 0; i < s.damping_zones.size(); ++i) {
      const std::string p = index_path("sph.damping_zones", i);
      const Span z{s.damping_zones[i][0], s.damping_zones[i][1]};
      if (valid_span(p, z, "a damping zone's") && !inside(z, d))
        rd_.error(p, fmt::format("damping zone {} is not inside the SPH domain {}", show(z), show(d)));
    }
    if (s.wave_maker && clean("sph.wave_maker.x") && !contains(d, s.wave_maker_x))
      rd_.error("sph.wave_maker.x", fmt::format("the wave maker at x = {} is outside the SPH "
                                                "domain {}", s.wave_maker_x, show(d)));
  }

  static bool touches_end(const Span& r, const Span& d) {
    const double tol = 1e-9 * std::max(1.0, d.hi - d.lo);
    return std::abs(r.lo - d.lo) <= tol || std::abs(r.hi - d.hi) <= tol;
  }

  void coupling() {
    if (!c_.coupling.present || case_3d()) return;  // (refused in 3D: refuse_in_3d)
    const auto& k = c_.coupling;
    if (!present("sph"))
      rd_.error("coupling", "coupling needs an sph: section (the near field it couples)");
    if (clean("coupling.source") && k.source == FarField::fnpf && !present("fnpf"))
      rd_.error("coupling.source", "source 'fnpf' needs an fnpf: section; without one use "
                                   "source: theory, still or current");
    if (clean("coupling.source") && k.source == FarField::theory && !present("waves"))
      rd_.error("coupling.source", "source 'theory' needs a waves: section");
    for (std::size_t i = 0; i < k.regions.size(); ++i) coupling_region(i);
    regions_one_per_end();
    if (clean("coupling.source") && k.source == FarField::fnpf && clean("initial.type") && c_.initial != Initial::still)
      rd_.error("initial.type", "a coupled run starts from still water (initial: {type: still}); "
                                "the waves come in through the generation zone");
    if (c_.fnpf && k.source == FarField::fnpf && k.feedback_over == FeedbackOver::sph && sph_ok_ && domains_ok_)
      feedback_over_zones();
    if (c_.fnpf && k.source == FarField::fnpf) explicit_coupling_zones();
  }

  // coupling.regions[i]: inside the SPH domain at one of its ends, over flat bed, inside an
  // FNPF domain that ends at its L_b
  void coupling_region(std::size_t i) {
    const auto& k = c_.coupling;
    const std::string p = index_path("coupling.regions", i);
    const Span r{k.regions[i][0], k.regions[i][1]};
    if (!valid_span(p, r, "a coupling region's")) return;
    if (sph_ok_ && !inside(r, sph_))
      rd_.error(p, fmt::format("coupling region {} is not inside the SPH domain {}", show(r),
                               show(sph_)));
    else if (sph_ok_ && !touches_end(r, sph_))
      rd_.error(p, fmt::format("coupling region {} must start at the SPH domain's x_min or end "
                               "at its x_max {}: it is the relaxation zone of an open end",
                               show(r), show(sph_)));
    else if (sph_ok_ && c_.sph.dx > 0 && !flat_bed(r))
      rd_.error(p, fmt::format("coupling region {} and its open zone lie over a sloping bed "
                               "(z from {:.4f} to {:.4f} m): the open boundary fills its open "
                               "zone from one bed level, which is unstable at a sloping bed; "
                               "move the region (and the SPH domain's end) onto flat bed",
                               show(r), bed_lo_, bed_hi_));
    else if (k.source == FarField::fnpf && c_.fnpf && domains_ok_ &&
             std::none_of(domains_.begin(), domains_.end(),
                          [&](const Span& d) { return inside(r, d); }))
      rd_.error(p, fmt::format("coupling region {} is not inside an FNPF domain ({})", show(r),
                               show_all(domains_)));
    else if (k.source == FarField::fnpf && c_.fnpf && domains_ok_ && sph_ok_)
      fnpf_ends_at(p, r);
  }

  void fnpf_ends_at(const std::string& p, const Span& r) {
    const auto& k = c_.coupling;
    // the FNPF domain ends where the SPH takes over, at L_b (the paper's layouts): an
    // FNPF stretch beyond it, under the SPH's fluid zone, rings against its wall and
    // goes unstable (docs/theory.md) ... unless it goes on to an absorbing zone
    const bool left = std::abs(r.lo - sph_.lo) <= 1e-9 * std::max(1.0, sph_.hi - sph_.lo);
    for (const auto& d : domains_) {
      if (!inside(r, d)) continue;
      const double end = left ? d.hi : d.lo, lb = left ? r.hi : r.lo;
      const bool absorbed = std::any_of(
          c_.fnpf->relaxation_zones.begin(), c_.fnpf->relaxation_zones.end(),
          [&](const RelaxationZone& z) {
            // a generation zone absorbs too: it relaxes toward the incident wave
            return (z.kind == ZoneType::absorb || z.kind == ZoneType::generate) &&
                   std::abs((left ? z.x_max : z.x_min) - end) <= eps_ &&
                   (left ? z.x_min >= lb - eps_ : z.x_max <= lb + eps_);
          });
      // ... or, with feedback_over: sph, ends within the SPH (relaxed toward it throughout)
      const bool covered = k.feedback_over == FeedbackOver::sph && (left ? end <= sph_.hi + eps_ : end >= sph_.lo - eps_);
      if (std::abs(end - lb) > eps_ && !absorbed && !covered)
        rd_.error(p, fmt::format("the FNPF domain {} must end at this coupling region's SPH "
                                 "side, x = {} (L_b), where the SPH takes over, or go on to "
                                 "an absorb (or generate) zone at its end; it ends at {}",
                                 show(d), lb, end));
      break;
    }
  }

  // one region per open end
  void regions_one_per_end() {
    const auto& k = c_.coupling;
    for (std::size_t i = 0; i < k.regions.size() && sph_ok_; ++i)
      for (std::size_t j = 0; j < i; ++j) {
        const Span a{k.regions[j][0], k.regions[j][1]}, b{k.regions[i][0], k.regions[i][1]};
        const bool left_a = std::abs(a.lo - sph_.lo) <= eps_, left_b = std::abs(b.lo - sph_.lo) <= eps_;
        const bool right_a = std::abs(a.hi - sph_.hi) <= eps_, right_b = std::abs(b.hi - sph_.hi) <= eps_;
        if ((left_a && left_b) || (right_a && right_b && !(left_a || left_b)))
          rd_.error(index_path("coupling.regions", i),
                    fmt::format("coupling region {} is at the same end of the SPH domain as "
                                "coupling.regions[{}] {}: one region per open end",
                                show(b), j, show(a)));
      }
  }

  // feedback_over: sph extends each coupling zone from its open end to the SPH's far end
  // (two regions: half-way between their fluid sides), within its FNPF domain; no FNPF
  // zone of its own may lie there
  void feedback_over_zones() {
    const auto& k = c_.coupling;
    for (std::size_t i = 0; i < k.regions.size(); ++i) {
      const Span r{k.regions[i][0], k.regions[i][1]};
      const bool left = std::abs(r.lo - sph_.lo) <= eps_;
      double x_far = left ? sph_.hi : sph_.lo;
      if (k.regions.size() == 2) {
        const auto& o = k.regions[1 - i];
        const double fluid_o = std::abs(o[0] - sph_.lo) <= eps_ ? o[1] : o[0];
        x_far = 0.5 * ((left ? r.hi : r.lo) + fluid_o);
      }
      const double mid = 0.5 * (r.lo + r.hi);
      const auto d = std::find_if(domains_.begin(), domains_.end(), [&](const Span& s) { return contains(s, mid); });
      if (d == domains_.end()) continue;
      x_far = std::clamp(x_far, d->lo, d->hi);
      const double x_open = left ? r.lo : r.hi;
      const Span zone{std::min(x_open, x_far), std::max(x_open, x_far)};
      for (std::size_t j = 0; j < c_.fnpf->relaxation_zones.size(); ++j) {
        const auto& z = c_.fnpf->relaxation_zones[j];
        if (z.kind == ZoneType::coupling || !contains(*d, 0.5 * (z.x_min + z.x_max))) continue;
        if (z.x_min < zone.hi - eps_ && z.x_max > zone.lo + eps_)
          rd_.error("coupling.feedback_over",
                    fmt::format("with feedback_over: sph the FNPF coupling zone covers {} m, which "
                                "the FNPF {} zone fnpf.relaxation_zones[{}] [{}, {}] overlaps; start "
                                "that zone at or beyond {} m",
                                show(zone), z.kind, j, z.x_min, z.x_max,
                                z.x_min > zone.lo ? zone.hi : zone.lo));
      }
    }
  }

  // an explicit coupling zone is one of the regions (each region makes its own otherwise)
  void explicit_coupling_zones() {
    const auto& k = c_.coupling;
    for (std::size_t j = 0; j < c_.fnpf->relaxation_zones.size(); ++j) {
      const auto& z = c_.fnpf->relaxation_zones[j];
      if (z.kind != ZoneType::coupling) continue;
      const bool region = std::any_of(k.regions.begin(), k.regions.end(), [&](const auto& r) {
        return std::abs(r[0] - z.x_min) <= eps_ && std::abs(r[1] - z.x_max) <= eps_;
      });
      if (!region)
        rd_.error(index_path("fnpf.relaxation_zones", j),
                  fmt::format("coupling zone [{}, {}] is not one of coupling.regions: a coupling "
                              "zone is a coupling region (and may be left out: each region makes "
                              "its own)",
                              z.x_min, z.x_max));
    }
  }

  // The bed over a coupling region and its open zone (three smoothing lengths beyond the
  // SPH end, more than the kernel support) is flat within dx/10.
  bool flat_bed(const Span& r) {
    const double dx = c_.sph.dx, reach = 3.0 * c_.sph.h_over_dx * dx;
    const bool left = std::abs(r.lo - sph_.lo) <= 1e-9 * std::max(1.0, sph_.hi - sph_.lo);
    const double a = left ? r.lo - reach : r.lo, b = left ? r.hi : r.hi + reach;
    bed_lo_ = bed_hi_ = c_.bed(a);
    const int n = 200;
    for (int q = 1; q <= n; ++q) {
      const double z = c_.bed(a + (b - a) * q / n);
      bed_lo_ = std::min(bed_lo_, z);
      bed_hi_ = std::max(bed_hi_, z);
    }
    return bed_hi_ - bed_lo_ <= 0.1 * dx;
  }
  double bed_lo_ = 0.0, bed_hi_ = 0.0;

  // The names of a list's elements: letters, digits, '_', '.', '-' (they become CSV
  // headers), each once.
  template <class Name>
  void names(const std::string& list, const std::string& what, std::size_t n, Name name) {
    std::vector<std::pair<std::string, std::size_t>> seen;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string p = index_path(list, i);
      if (!clean(p + ".name")) continue;
      const std::string nm = name(i);
      const bool good = !nm.empty() && std::all_of(nm.begin(), nm.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-';
      });
      if (!good)
        rd_.error(p + ".name", fmt::format("{} name '{}' is not allowed: use letters, digits, "
                                           "'_', '.' and '-' (names become CSV headers)", what, nm));
      const auto dup = std::find_if(seen.begin(), seen.end(), [&](const auto& q) { return q.first == nm; });
      if (dup != seen.end())
        rd_.error(p + ".name", fmt::format("duplicate {} name '{}' (also {}[{}])", what, nm, list, dup->second));
      else
        seen.emplace_back(nm, i);
    }
  }

  template <class Name, class X>
  void points(const std::string& list, const std::string& what, std::size_t n, Name name, X xof) {
    names(list, what, n, name);
    const bool fnpf_only = c_.fnpf && !c_.sph.present;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string p = index_path(list, i);
      const std::string nm = name(i);
      if (!clean(p + ".x")) continue;
      const double x = xof(i);
      if (tank_ok_ && !contains(tank_, x)) {
        rd_.error(p + ".x", fmt::format("{} '{}' at x = {} is outside the tank {}", what, nm, x,
                                        show(tank_)));
        continue;
      }
      const bool models_ok = (!c_.fnpf || domains_ok_) && (!c_.sph.present || sph_ok_);
      if (!models_ok || (!c_.fnpf && !c_.sph.present)) continue;
      const bool in_fnpf = std::any_of(domains_.begin(), domains_.end(),
                                       [&](const Span& d) { return contains(d, x); });
      const bool in_sph = c_.sph.present && contains(sph_, x);
      if (in_fnpf || in_sph) continue;
      if (fnpf_only)
        rd_.error(p + ".x", fmt::format("{} '{}' at x = {} is outside every FNPF domain ({})",
                                        what, nm, x, show_all(domains_)));
      else
        rd_.error(p + ".x", fmt::format("{} '{}' at x = {} is outside every model domain "
                                        "(FNPF: {}; SPH: {})", what, nm, x,
                                        domains_.empty() ? "none" : show_all(domains_),
                                        c_.sph.present ? show(sph_) : "none"));
    }
  }

  // Fixed structures (sph/structure.hpp): named, simple counter-clockwise polygons inside
  // the SPH domain, a kernel support clear of the end walls and the coupling regions (the
  // walls' ghosts and the structures' do not share a corner), and of the bed unless they
  // stand on a flat stretch of it.
  void structures() {
    if (c_.structures.empty() || case_3d()) return;  // (refused in 3D: refuse_in_3d)
    if (!c_.sph.present) {
      rd_.error("structures", "structures stand in the SPH domain: add an sph: section");
      return;
    }
    if (c_.structures.size() > 100) {
      rd_.error("structures", fmt::format("{} structures: at most 100", c_.structures.size()));
      return;
    }
    const auto& s = c_.sph;
    const double support = support_over_h(s.kernel) * s.h_over_dx * s.dx;
    const bool bed_ok = clean("water_depth") && clean("bathymetry");
    names("structures", "structure", c_.structures.size(), [&](std::size_t i) { return c_.structures[i].name; });
    for (std::size_t i = 0; i < c_.structures.size(); ++i) {
      const std::string p = index_path("structures", i);
      const auto& st = c_.structures[i];
      if (!clean(p + ".polygon")) continue;
      const auto& poly = st.polygon;
      const std::size_t n = poly.size();
      if (n < 3 || n > kMaxPolygonPoints) {
        rd_.error(p + ".polygon", fmt::format("a polygon needs 3 to {} points [x, z], got {} (each face costs "
                                              "every step: docs/case-format.md)",
                                              kMaxPolygonPoints, n));
        continue;
      }
      if (!polygon_shape(p, "structure", "structures", st.name, st.polygon)) continue;
      if (sph_ok_ && !within_sph(p, st)) continue;
      if (!sph_ok_ || !clean("sph.dx") || !(s.dx > 0)) continue;
      bool stands_ok = true;
      const bool standing = bed_ok && stands_on_bed(p, st, support, stands_ok);
      if (!stands_ok) continue;
      if (bed_ok && !faces_on_lattice(p, st, standing)) continue;
      structure_clearance(p, st, support, standing, bed_ok);
    }
  }

  bool on_bed(const std::array<double, 2>& q) const { return std::abs(q[1] - c_.bed(q[0])) < 1e-6; }

  // A structure stands on the bed when one of its edges lies on it: the bed must then be
  // flat beneath it and a support either side, and no point may lie below it (the
  // bed's ghosts beneath it mirror into the water beside it: Structures::mirror_out).
  // ok: false when it stands there wrongly (reported).
  bool stands_on_bed(const std::string& p, const Structure& st, double support, bool& ok) {
    const auto& poly = st.polygon;
    const std::size_t n = poly.size();
    bool standing = false;
    double x_lo = poly[0][0], x_hi = poly[0][0];
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = poly[k];
      const auto& b = poly[(k + 1) % n];
      standing |= on_bed(a) && on_bed(b);
      x_lo = std::min(x_lo, a[0]), x_hi = std::max(x_hi, a[0]);
    }
    if (!standing) return false;
    const double tol = 1e-6, zb = c_.bed(x_lo);
    bool flat = true, above = true;
    for (double x = x_lo - support; x <= x_hi + support; x += 0.25 * c_.sph.dx)
      flat &= std::abs(c_.bed(x) - zb) < tol;
    for (const auto& a : poly) above &= a[1] > c_.bed(a[0]) - tol;
    if (!flat || !above) {
      rd_.error(p + ".polygon",
                fmt::format("structure '{}' stands on the bed: {}", st.name,
                            !above ? "no point may lie below the bed"
                                   : fmt::format("the bed must be flat beneath it and {:.3g} m "
                                                 "(a kernel support) either side", support)));
      ok = false;
    }
    return true;
  }

  // A face along x or z in the water lies on a line of the SPH lattice (x_min + i dx,
  // -d + k dx, d the deepest water over the SPH domain), midway between its sites: the
  // water then starts dx/2 from the face and the body's ghosts dx/2 inside it, as at the
  // walls. A face
  // through the sites leaves a gap of 1.5 dx (the flow it drives reached 0.3 m/s in
  // still water: docs/validation/sph_structures.md).
  // true: every such face lies on one (or none there), false: one reported
  bool faces_on_lattice(const std::string& p, const Structure& st, bool standing) {
    const auto& s = c_.sph;
    const auto& poly = st.polygon;
    const std::size_t n = poly.size();
    const double z0 = -c_.max_depth(s.x_min, s.x_max);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = poly[k];
      const auto& b = poly[(k + 1) % n];
      const int axis = a[0] == b[0] ? 0 : (a[1] == b[1] ? 1 : -1);
      if (axis < 0) continue;
      // a foot on the bed and a top above the still water meet no water's lattice
      if (axis == 1 && (a[1] > 0.0 || (standing && on_bed(a)))) continue;
      const double origin = axis == 0 ? s.x_min : z0, v = a[axis];
      const double q = (v - origin) / s.dx;
      if (std::abs(q - std::round(q)) <= 0.1) continue;
      rd_.error(p + ".polygon",
                fmt::format("structure '{}': its face at {} = {:.6g} m lies between the SPH "
                            "lattice's lines {} = {:.6g} + k dx: put it on one, e.g. {:.6g} or "
                            "{:.6g} m, so that the water starts dx/2 from it",
                            st.name, axis == 0 ? "x" : "z", v, axis == 0 ? "x" : "z", origin,
                            origin + std::floor(q) * s.dx, origin + std::ceil(q) * s.dx));
      return false;
    }
    return true;
  }

  // each edge sampled every dx/4: its clearance from the ends, the bed and the regions
  // (of a standing structure, the bed's clearance of the edges that do not touch it: a
  // sill lower than a support would let the water on it see the bed's ghosts beneath)
  void structure_clearance(const std::string& p, const Structure& st, double support, bool standing, bool bed_ok) {
    const auto& s = c_.sph;
    const auto& poly = st.polygon;
    const std::size_t n = poly.size();
    bool reported = false;
    for (std::size_t k = 0; k < n && !reported; ++k) {
      const auto& a = poly[k];
      const auto& b = poly[(k + 1) % n];
      const bool foot = standing && (on_bed(a) || on_bed(b));
      const int m = std::max(1, static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / (0.25 * s.dx))));
      for (int q = 0; q <= m && !reported; ++q) {
        const double x = a[0] + (b[0] - a[0]) * q / m, z = a[1] + (b[1] - a[1]) * q / m;
        std::string why;
        if (x < sph_.lo + support || x > sph_.hi - support)
          why = fmt::format("within {:.3g} m of the SPH domain's end {}", support, show(sph_));
        else if (bed_ok && !foot && z < c_.bed(x) + support)
          why = fmt::format("within {:.3g} m of the bed (z = {:.4g} m there)", support, c_.bed(x));
        else if (c_.coupling.present)
          for (const auto& r : c_.coupling.regions)
            if (x > r[0] - support && x < r[1] + support)
              why = fmt::format("within {:.3g} m of the coupling region [{}, {}]", support, r[0], r[1]);
        if (why.empty()) continue;
        rd_.error(p + ".polygon",
                  fmt::format("structure '{}' reaches ({:.4g}, {:.4g}) m, {}: a structure must "
                              "stay a kernel support (3h Gaussian, 2h Wendland C2) clear of the "
                              "end walls and the coupling regions, and of the bed unless it "
                              "stands on it (an edge along the bed)",
                              st.name, x, z, why));
        reported = true;
      }
    }
  }

  // A structure's polygon: distinct consecutive points, simple (no two edges meet but
  // neighbours at their shared point), counter-clockwise and convex. The ghosts of a face
  // mirror the water across it, and at a concave corner the water sees neither face's
  // ghosts whole: an L block drives a flow in still water and its lift at rest falls short
  // of its buoyancy (docs/validation/hostile_input.md).
  // (A body's too: `what` names it, `plural` its kind.)
  bool polygon_shape(const std::string& p, const char* what, const char* plural, const std::string& name,
                     const polygon::Polygon& poly) {
    namespace pg = polygon;
    if (const auto k = pg::repeated_point(poly, 1e-9)) {
      const std::size_t j = (*k + 1) % poly.size();
      rd_.error(p + ".polygon", fmt::format("points {} and {} are the same point ({}, {}): remove one", *k, j,
                                            poly[*k][0], poly[*k][1]));
      return false;
    }
    if (const auto e = pg::self_intersection(poly)) {
      rd_.error(p + ".polygon", fmt::format("edges {0}-{1} and {2}-{3} meet: the polygon crosses or touches "
                                            "itself (a bow-tie); it must be simple",
                                            e->first, (e->first + 1) % poly.size(), e->second,
                                            (e->second + 1) % poly.size()));
      return false;
    }
    const double a2 = pg::area2(poly);
    if (!(a2 > 0.0)) {
      rd_.error(p + ".polygon", a2 < 0.0 ? "the points run clockwise: list them counter-clockwise "
                                           "(the body on their left)"
                                         : "the polygon has no area");
      return false;
    }
    if (const auto k = pg::reflex_point(poly)) {
      rd_.error(p + ".polygon",
                fmt::format("{0} '{1}' is concave at point {2} ({3}, {4}): {5} must be convex (the "
                            "ghosts at a concave corner leave the water beside it without its support); "
                            "use its convex hull, or convex {5} a kernel support apart",
                            what, name, *k, poly[*k][0], poly[*k][1], plural));
      return false;
    }
    return true;
  }

  // A structure that does not reach into the SPH domain at all is named as such (the
  // clearance check below speaks of the parts near its ends); one with a point outside it
  // is refused too (the checks below walk its edges in steps of dx/4)
  bool within_sph(const std::string& p, const Structure& st) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& q : st.polygon) lo = std::min(lo, q[0]), hi = std::max(hi, q[0]);
    if (!(hi > sph_.lo && lo < sph_.hi)) {
      rd_.error(p + ".polygon", fmt::format("structure '{}' spans x = [{}, {}], outside the SPH domain {}: "
                                            "structures stand in the SPH's water",
                                            st.name, lo, hi, show(sph_)));
      return false;
    }
    // every point within the domain, and within kMaxStructureHeight of the still water
    for (std::size_t k = 0; k < st.polygon.size(); ++k) {
      const auto& q = st.polygon[k];
      if (q[0] >= sph_.lo && q[0] <= sph_.hi && std::abs(q[1]) <= kMaxStructureHeight) continue;
      rd_.error(p + ".polygon", fmt::format("structure '{}': point {} ({}, {}) lies outside the SPH domain {} "
                                            "or more than {} m from the still water: a structure stands in "
                                            "the SPH's water",
                                            st.name, k, q[0], q[1], show(sph_), kMaxStructureHeight));
      return false;
    }
    return true;
  }

  // Two structures neither overlap, touch nor hold one another, and stand a kernel support
  // apart: each one's ghosts would otherwise lie in the other's solid or among the water
  // that the other's faces hold (overlapping blocks drive a flow in still water).
  void structure_pairs() {
    if (c_.structures.size() < 2 || !sph_ok_ || !clean("sph.dx") || !(c_.sph.dx > 0)) return;
    const double support = support_over_h(c_.sph.kernel) * c_.sph.h_over_dx * c_.sph.dx;
    for (std::size_t i = 0; i < c_.structures.size(); ++i)
      for (std::size_t j = i + 1; j < c_.structures.size(); ++j) {
        const auto &a = c_.structures[i], &b = c_.structures[j];
        const std::string pa = index_path("structures", i), pb = index_path("structures", j);
        if (!clean(pa + ".polygon") || !clean(pb + ".polygon") || a.polygon.size() < 3 || b.polygon.size() < 3)
          continue;
        const double gap = polygon::distance(a.polygon, b.polygon);
        if (gap >= support) continue;
        rd_.error(pb + ".polygon",
                  gap == 0.0 ? fmt::format("structure '{}' overlaps, touches or holds structure '{}' ({}): "
                                           "structures must be apart; make one polygon of them if they are "
                                           "one body",
                                           b.name, a.name, pa)
                             : fmt::format("structure '{}' stands {:.3g} m from structure '{}' ({}), less than a "
                                           "kernel support ({:.3g} m): move them apart, or make one polygon",
                                           b.name, gap, a.name, pa, support));
      }
  }

  // The structures that cut the still-water line z = 0 at x (the water is not there)
  std::optional<std::size_t> solid_at_surface(double x) const {
    for (std::size_t k = 0; k < c_.structures.size(); ++k) {
      const auto& poly = c_.structures[k].polygon;
      if (poly.size() < 3) continue;
      const auto r = polygon::z_range_at(poly, x);
      if (r[0] < -1e-12 && r[1] > 1e-12) return k;
    }
    return std::nullopt;
  }

  // Gauges read the surface and probes the water: neither inside a structure
  void points_in_solids() {
    if (c_.structures.empty() || !clean("structures")) return;
    for (std::size_t i = 0; i < c_.gauges.size(); ++i) {
      const std::string p = index_path("gauges", i);
      if (!clean(p + ".x")) continue;
      if (const auto k = solid_at_surface(c_.gauges[i].x))
        rd_.error(p + ".x", fmt::format("gauge '{}' at x = {} is inside structure '{}', which cuts the still "
                                        "water there: a gauge reads the water's surface; move it into the water",
                                        c_.gauges[i].name, c_.gauges[i].x, c_.structures[*k].name));
    }
    for (std::size_t i = 0; i < c_.probes.size(); ++i) {
      const std::string p = index_path("probes", i);
      if (!clean(p + ".x") || !clean(p + ".z")) continue;
      const auto& pr = c_.probes[i];
      for (const auto& st : c_.structures)
        if (st.polygon.size() >= 3 && polygon::contains(st.polygon, {pr.x, pr.z})) {
          rd_.error(p, fmt::format("probe '{}' at (x, z) = ({}, {}) is inside structure '{}': a probe samples "
                                   "the water; move it out of the solid",
                                   pr.name, pr.x, pr.z, st.name));
          break;
        }
    }
  }

  // A chamber's air is held by a wall on each side: a tank end that is a wall (not an open
  // end), or a structure whose face is the chamber's end and which cuts the still water; no
  // structure cuts the water inside it, it holds some particles' width, no other chamber
  // shares its span, and it stays a kernel support clear of the coupling regions (as the
  // structures do).
  void chamber_walls(const std::string& p, const Chamber& ch) {
    if (!sph_ok_ || !clean("sph.dx") || !(c_.sph.dx > 0)) return;
    const double dx = c_.sph.dx, tol = 0.5 * dx;
    const double support = support_over_h(c_.sph.kernel) * c_.sph.h_over_dx * dx;
    if (ch.x_max - ch.x_min < kMinChamberCells * dx) {
      rd_.error(p + ".x_max", fmt::format("chamber '{}' is {:.3g} m wide, less than {} particle spacings "
                                          "(dx = {}): its level is read from the water beneath it",
                                          ch.name, ch.x_max - ch.x_min, kMinChamberCells, dx));
      return;
    }
    const auto wall_at = [&](double x, int side) {  // side -1: the chamber's left end
      const bool open_end = c_.coupling.present &&
          std::any_of(c_.coupling.regions.begin(), c_.coupling.regions.end(), [&](const auto& r) {
            return side < 0 ? std::abs(r[0] - sph_.lo) <= tol : std::abs(r[1] - sph_.hi) <= tol;
          });
      if (std::abs(x - (side < 0 ? sph_.lo : sph_.hi)) <= tol) return !open_end;
      return solid_at_surface(x + side * 1e-6 * dx).has_value();  // just outside the chamber's end
    };
    for (int side : {-1, 1}) {
      const double x = side < 0 ? ch.x_min : ch.x_max;
      if (!wall_at(x, side))
        rd_.error(p + (side < 0 ? ".x_min" : ".x_max"),
                  fmt::format("chamber '{}' has no wall at its {} end x = {}: put it against a structure that "
                              "cuts the still water (the lip, a back wall) or against a tank end wall",
                              ch.name, side < 0 ? "left" : "right", x));
    }
    for (double x = ch.x_min + 0.5 * dx; x < ch.x_max - 0.5 * dx; x += 0.25 * dx)
      if (const auto k = solid_at_surface(x)) {
        rd_.error(p, fmt::format("structure '{}' cuts the still water inside chamber '{}' [{}, {}] (at x = {:.4g}): "
                                 "a chamber's air spans one free surface; split it at the wall",
                                 c_.structures[*k].name, ch.name, ch.x_min, ch.x_max, x));
        break;
      }
    if (c_.coupling.present)
      for (const auto& r : c_.coupling.regions)
        if (ch.x_min < r[1] + support && ch.x_max > r[0] - support) {
          rd_.error(p, fmt::format("chamber '{}' [{}, {}] reaches within a kernel support ({:.3g} m) of the "
                                   "coupling region [{}, {}]: keep it clear, as structures are",
                                   ch.name, ch.x_min, ch.x_max, support, r[0], r[1]));
          break;
        }
  }

  // Chambers: named, inside the SPH domain, their ceiling above the still water.
  void chambers() {
    if (c_.chambers.empty() || case_3d()) return;  // (refused in 3D: refuse_in_3d)
    if (!c_.sph.present) {
      rd_.error("chambers", "a chamber holds the air over SPH water: add an sph: section");
      return;
    }
    if (c_.chambers.size() > 100) {
      rd_.error("chambers", fmt::format("{} chambers: at most 100", c_.chambers.size()));
      return;
    }
    names("chambers", "chamber", c_.chambers.size(), [&](std::size_t i) { return c_.chambers[i].name; });
    for (std::size_t i = 0; i < c_.chambers.size(); ++i) {
      const std::string p = index_path("chambers", i);
      const auto& ch = c_.chambers[i];
      const Span s{ch.x_min, ch.x_max};
      if (!valid_span(p, s, "a chamber's")) continue;
      if (sph_ok_ && !inside(s, sph_))
        rd_.error(p, fmt::format("chamber {} is not inside the SPH domain {}", show(s), show(sph_)));
      if (clean(p + ".ceiling") && !(ch.ceiling > 0.0))
        rd_.error(p + ".ceiling", fmt::format("the ceiling z = {} m must be above the still water "
                                              "(z = 0)", ch.ceiling));
      if (sph_ok_ && inside(s, sph_) && clean("structures")) chamber_walls(p, ch);
      for (std::size_t j = 0; j < i; ++j) {
        const auto& o = c_.chambers[j];
        if (ch.x_min < o.x_max - eps_ && o.x_min < ch.x_max - eps_)
          rd_.error(p, fmt::format("chamber '{}' [{}, {}] overlaps chamber '{}' [{}, {}] ({}): each chamber "
                                   "holds its own air",
                                   ch.name, ch.x_min, ch.x_max, o.name, o.x_min, o.x_max, index_path("chambers", j)));
      }
    }
  }

  // Moving bodies (sph/rigid_body.hpp): named, their polygons as the structures' (3 to
  // kMaxPolygonPoints points, simple, counter-clockwise, convex), and at t = 0 and over every
  // pose their motion reaches (swept_hull) inside the SPH domain, a kernel support clear of
  // its ends, of the coupling regions (the open ends' relaxation zones, whose open zones lie
  // beyond the ends), of the bed, of the structures and of each other: the moving ghosts
  // mirror the water across a body's faces as the structures' do, and must not share it
  // with another solid's.
  void bodies() {
    if (c_.bodies.empty() || case_3d()) return;  // (refused in 3D: refuse_in_3d)
    if (!c_.sph.present) {
      rd_.error("bodies", "bodies move in the SPH's water: add an sph: section");
      return;
    }
    if (c_.bodies.size() > 100) {
      rd_.error("bodies", fmt::format("{} bodies: at most 100", c_.bodies.size()));
      return;
    }
    names("bodies", "body", c_.bodies.size(), [&](std::size_t i) { return c_.bodies[i].name; });
    const bool geometry_ok = sph_ok_ && clean("sph.dx") && c_.sph.dx > 0 && clean("water_depth") && clean("bathymetry");
    std::vector<std::optional<polygon::Polygon>> swept(c_.bodies.size());
    for (std::size_t i = 0; i < c_.bodies.size(); ++i) {
      const std::string p = index_path("bodies", i);
      const Body& b = c_.bodies[i];
      if (!clean(p + ".polygon")) continue;
      if (b.polygon.size() < 3 || b.polygon.size() > kMaxPolygonPoints) {
        rd_.error(p + ".polygon", fmt::format("a polygon needs 3 to {} points [x, z], got {} (each face costs "
                                              "every step: docs/case-format.md)",
                                              kMaxPolygonPoints, b.polygon.size()));
        continue;
      }
      if (!polygon_shape(p, "body", "bodies", b.name, b.polygon) || !geometry_ok) continue;
      if (!clean(p + ".motion") || !clean(p + ".initial") || !clean(p + ".limits") ||
          !clean(p + ".centre_of_gravity"))
        continue;
      if (!body_clearance(p + ".polygon", b, b.polygon, "at t = 0")) continue;
      polygon::Polygon hull = swept_hull(b, c_.sph.dx);
      if (!body_clearance(motion_key(p, b), b, hull, motion_words(b))) continue;
      swept[i] = std::move(hull);
    }
    body_overlaps(swept);
  }

  // Where a problem of the swept poses is reported, and how the message names them
  static std::string motion_key(const std::string& p, const Body& b) {
    if (b.motion == BodyMotion::prescribed) return p + ".motion";
    return p + (b.limit_x || b.limit_z || b.limit_theta ? ".limits" : ".initial");
  }
  static std::string motion_words(const Body& b) {
    if (b.motion == BodyMotion::prescribed) return "over its prescribed motion's extremes";
    if (b.limit_x || b.limit_z || b.limit_theta) return "over its limits";
    return "at its start pose (initial)";
  }

  // Every point of the polygon's edges, sampled every dx/4, inside the SPH domain and a
  // kernel support clear of its ends, the coupling regions and the bed; true when it is.
  // The vertices are tried first without the clearance: a point outside names the worse
  // problem (a convex polygon that leaves the domain leaves it at a vertex).
  bool body_clearance(const std::string& key, const Body& b, const polygon::Polygon& poly, const std::string& when) {
    const auto& s = c_.sph;
    const double support = support_over_h(s.kernel) * s.h_over_dx * s.dx;
    const auto clear = [&](double x, double z, double clearance) {
      const std::string why = body_point_problem(x, z, clearance);
      if (why.empty()) return true;
      rd_.error(key, fmt::format("body '{}' reaches ({:.4g}, {:.4g}) m {}, {}: a body must stay inside the "
                                 "SPH domain, a kernel support (3h Gaussian, 2h Wendland C2) clear of its end "
                                 "walls, the coupling regions and the bed, over every pose its motion reaches "
                                 "(docs/case-format.md, \"bodies\"); move it, or narrow its motion",
                                 b.name, x, z, when, why));
      return false;
    };
    for (const auto& q : poly)
      if (!clear(q[0], q[1], 0.0)) return false;
    const std::size_t n = poly.size();
    for (std::size_t k = 0; k < n; ++k) {
      const auto& a = poly[k];
      const auto& e = poly[(k + 1) % n];
      const int m = std::max(1, static_cast<int>(std::ceil(std::hypot(e[0] - a[0], e[1] - a[1]) / (0.25 * s.dx))));
      for (int q = 0; q <= m; ++q)
        if (!clear(a[0] + (e[0] - a[0]) * q / m, a[1] + (e[1] - a[1]) * q / m, support)) return false;
    }
    return true;
  }

  // What is wrong with a body's point (x, z) ("" when nothing)
  std::string body_point_problem(double x, double z, double support) const {
    if (x < sph_.lo || x > sph_.hi)
      return fmt::format("outside the SPH domain {}", show(sph_));
    if (std::abs(z) > kMaxStructureHeight)
      return fmt::format("more than {} m from the still water", kMaxStructureHeight);
    if (c_.coupling.present)
      for (const auto& r : c_.coupling.regions)
        if (x > r[0] - support && x < r[1] + support)
          return fmt::format("{} the coupling region [{}, {}] (an open end's relaxation zone; its open zone "
                             "lies beyond the SPH domain's end)",
                             x >= r[0] && x <= r[1] ? "inside" : fmt::format("within {:.3g} m of", support), r[0], r[1]);
    if (x < sph_.lo + support || x > sph_.hi - support)
      return fmt::format("within {:.3g} m of the SPH domain's end {}", support, show(sph_));
    const double zb = c_.bed(x);
    if (z < zb + support)
      return fmt::format("{} the bed (z = {:.4g} m there)", z < zb ? "below" : fmt::format("within {:.3g} m of", support), zb);
    return "";
  }

  // A body's swept poses a kernel support apart from every structure and from every other
  // body's (each reported once, at the later of a pair, at its polygon when the t = 0
  // poses are too close already)
  void body_overlaps(const std::vector<std::optional<polygon::Polygon>>& swept) {
    const double support = support_over_h(c_.sph.kernel) * c_.sph.h_over_dx * c_.sph.dx;
    // (now: the body's and the other's t = 0 polygons; hull: their swept hulls)
    const auto near = [&](const std::string& p, const Body& b, const polygon::Polygon& now,
                          const polygon::Polygon& hull, const polygon::Polygon& other_now,
                          const polygon::Polygon& other_hull, const std::string& what) {
      const double gap0 = polygon::distance(now, other_now);
      const double gap = gap0 < support ? gap0 : polygon::distance(hull, other_hull);
      if (gap >= support) return false;
      rd_.error(gap0 < support ? p + ".polygon" : motion_key(p, b),
                fmt::format("body '{}' {} {} {}: a body stays a kernel support ({:.3g} m) from every structure "
                            "and every other body over every pose its motion reaches; move it, or narrow its motion",
                            b.name, gap == 0.0 ? "overlaps or touches" : fmt::format("comes within {:.3g} m of", gap),
                            what, gap0 < support ? std::string("at t = 0") : motion_words(b), support));
      return true;
    };
    const bool structures_ok = clean("structures");
    for (std::size_t i = 0; i < swept.size(); ++i) {
      if (!swept[i]) continue;
      const std::string p = index_path("bodies", i);
      const Body& b = c_.bodies[i];
      bool reported = false;
      for (std::size_t k = 0; structures_ok && k < c_.structures.size() && !reported; ++k)
        if (c_.structures[k].polygon.size() >= 3)
          reported = near(p, b, b.polygon, *swept[i], c_.structures[k].polygon, c_.structures[k].polygon,
                          fmt::format("structure '{}' ({})", c_.structures[k].name, index_path("structures", k)));
      for (std::size_t j = 0; j < i && !reported; ++j)
        if (swept[j])
          reported = near(p, b, b.polygon, *swept[i], c_.bodies[j].polygon, *swept[j],
                          fmt::format("body '{}' ({})", c_.bodies[j].name, index_path("bodies", j)));
    }
  }

  void probe_depths() {
    if (!clean("water_depth") || !clean("bathymetry")) return;
    for (std::size_t i = 0; i < c_.probes.size(); ++i) {
      const std::string p = index_path("probes", i);
      if (!clean(p + ".x") || !clean(p + ".z")) continue;
      const auto& pr = c_.probes[i];
      const double zb = c_.bed(pr.x);
      if (pr.z < zb)
        rd_.error(p + ".z", fmt::format("probe '{}' at z = {} is below the bed (z = {} at x = {})",
                                        pr.name, pr.z, zb, pr.x));
    }
  }

  // The case name becomes the default output directory out/<name> and summary.json's
  // "case": plain letters, so that it stays inside out/ and is valid UTF-8.
  void name() {
    if (!clean("name") || c_.name.empty()) return;
    const bool good = std::all_of(c_.name.begin(), c_.name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' || ch == '-';
    }) && c_.name.find("..") == std::string::npos && c_.name != ".";
    if (!good)
      rd_.error("name", fmt::format("case name '{}' is not allowed: use letters, digits, '_', '.' "
                                    "and '-', not '.' alone (it names the output directory out/<name>)",
                                    c_.name));
    else if (c_.name.size() > kMaxCaseNameLength)
      rd_.error("name", fmt::format("the case name is {} characters long, over the limit of {} (it names the "
                                    "output directory out/<name>, and file systems allow 255 bytes)",
                                    c_.name.size(), kMaxCaseNameLength));
  }

  // Two FNPF domains over the same x would both count its water (and both be sampled).
  void overlapping_domains() {
    if (!domains_ok_) return;
    for (std::size_t i = 0; i < domains_.size(); ++i)
      for (std::size_t j = i + 1; j < domains_.size(); ++j)
        if (domains_[i].lo < domains_[j].hi - eps_ && domains_[j].lo < domains_[i].hi - eps_)
          rd_.error(index_path("fnpf.domains", j),
                    fmt::format("FNPF domain {} overlaps domain {} ({}): the domains must not "
                                "overlap",
                                show(domains_[j]), i, show(domains_[i])));
  }

  // Counts a run could not hold or finish: rows and fields written, steps, particles and
  // nodes (each far beyond what a run on one machine does; the check stops the overflow of
  // a count, or an output schedule that never advances).
  void counts() {
    const double t_end = c_.t_end;
    if (!(t_end > 0) || !clean("time.end")) return;
    auto too_many = [&](const std::string& key, double n, double limit, const std::string& what) {
      if (n > limit)
        rd_.error(key, fmt::format("{} would be {:.3g} (at most {:.0e}): {}", what, n, limit,
                                   "check the value and its unit"));
    };
    if (clean("output.gauges_every"))
      too_many("output.gauges_every", t_end / c_.gauges_every, 1e8, "the gauge rows over time.end");
    if (clean("output.fields_every") && c_.fields_every > 0)
      too_many("output.fields_every", t_end / c_.fields_every, 1e6, "the field files over time.end");
    if (c_.dt && clean("time.dt")) too_many("time.dt", t_end / *c_.dt, 1e10, "the time steps");
    if (c_.checkpoint_every > 0 && clean("output.checkpoint_every"))
      too_many("output.checkpoint_every", t_end / c_.checkpoint_every, 1e6, "the checkpoints");
    if (c_.fnpf)
      for (std::size_t i = 0; i < c_.fnpf->domains.size(); ++i) {
        const auto& d = c_.fnpf->domains[i];
        too_many(index_path("fnpf.domains", i), static_cast<double>(d.nx) * std::max(1, d.ny) * d.nz, 1e9,
                 "the FNPF nodes");
      }
    if (c_.sph.present && c_.sph.dx > 0 && clean("sph.dx")) {
      const double depth = c_.max_depth(c_.sph.x_min, c_.sph.x_max);
      too_many("sph.dx", (c_.sph.x_max - c_.sph.x_min) * depth / (c_.sph.dx * c_.sph.dx), 1e9,
               "the SPH particles");
    }
  }

  void needs() {
    if (present("fnpf") && present("sph") && !present("coupling") && !case_3d())
      rd_.error("", "a case with both fnpf: and sph: sections couples them: add coupling: "
                    "{source: fnpf, regions: [...]}");
    if (present("fnpf") && present("sph") && present("coupling") && clean("coupling.source") &&
        c_.coupling.source != FarField::fnpf)
      rd_.error("coupling.source", fmt::format("a case with both fnpf: and sph: sections couples "
                                               "them: source fnpf (got '{}'); without fnpf: use "
                                               "the analytic far field",
                                               c_.coupling.source));
    if (present("waves.current") && clean("waves.type") && c_.waves &&
        c_.waves->type != waves::WaveType::stream_function)
      rd_.error("waves.current", fmt::format("waves.current is the stream-function wave's current "
                                             "(Rienecker & Fenton); the '{}' wave has none: use "
                                             "type: stream_function, or drop it",
                                             waves::to_string(c_.waves->type)));
    if (!present("fnpf") && !present("sph"))
      rd_.error("", "nothing to run: add an fnpf: or sph: section");
    if (clean("initial.type") && c_.initial == Initial::waves && !present("waves"))
      rd_.error("initial.type", "initial type 'waves' needs a waves: section");
    if (c_.sph.wave_maker && !present("waves"))
      rd_.error("sph.wave_maker", "a wave maker needs a waves: section (its height and period)");
    settling();
  }

  // sph.settle_time: the SPH runs alone before t = 0 (sph::Flume::settle), from a still
  // start, with whatever drives it (paddle, analytic far field) still before t = 0. An FNPF
  // far field is not stepped then: it stays at its still start.
  void settling() {
    if (!c_.sph.present || !(c_.sph.settle_time > 0) || !clean("sph.settle_time")) return;
    if (clean("initial.type") && c_.initial != Initial::still)
      rd_.error("sph.settle_time",
                fmt::format("settling is for a start from still water; the initial state '{}' "
                            "would be lost in it: drop settle_time or use initial: {{type: still}}",
                            c_.initial));
    // each drive needs its own start-up ramp: the paddle the waves', an analytic far field
    // coupling.ramp_time (not given: the waves', none for a current)
    auto unramped = [&](const char* what, const char* key) {
      rd_.error("sph.settle_time",
                fmt::format("the {} starts at full strength (no start-up ramp), so it would "
                            "already drive the SPH during the settling before t = 0; give it a "
                            "ramp ({} > 0)",
                            what, key));
    };
    if (c_.sph.wave_maker && !(c_.ramp_time > 0)) unramped("wave maker", "waves.ramp_time");
    const auto& cp = c_.coupling;
    if (cp.present && (cp.source == FarField::theory || cp.source == FarField::current)) {
      const bool current = cp.source == FarField::current, own = cp.ramp_time.has_value();
      const double ramp = own ? *cp.ramp_time : current ? 0.0 : c_.ramp_time;
      if ((current || c_.waves) && !(ramp > 0))
        unramped("far field", own || current ? "coupling.ramp_time" : "waves.ramp_time");
    }
  }

  // The only call into src/waves, kept in one place so the reader can be built without it.
  void wave_theory() {
    if (!c_.waves || !clean("waves") || !clean("water_depth") || !clean("bathymetry") ||
        !clean("gravity"))
      return;
    const double depth = generation_depth(c_);
    if (!(depth > 0.0)) return;
    const auto& w = *c_.waves;
    const std::string what =
        fmt::format("cannot build the {} wave theory at depth {} m", waves::to_string(w.type), depth);
    try {
      (void)waves::make_wave_theory(w, depth, c_.gravity);
    } catch (const ParameterError& e) {
      for (const auto& p : e.problems())
        rd_.error(located(wave_key(p.parameter)), fmt::format("{}: {}", what, p.message));
    } catch (const std::exception& e) {
      rd_.error("waves", fmt::format("{}: {}", what, e.what()));
    }
  }

  // a wave key given in the file, where the message is located; else "waves"
  std::string located(const std::string& key) const {
    if (key.rfind("waves.", 0) == 0 && present(key)) return key;
    return "waves";
  }

  Reader& rd_;
  const Case& c_;
  double eps_ = 1e-9;
  bool tank_ok_ = false, domains_ok_ = false, sph_ok_ = false;
  Span tank_, sph_;
  std::vector<Span> domains_;
  std::vector<Span> domains_y_;  // each domain's y extent (2D: the whole line)
};

}  // namespace

double generation_depth(const Case& c) {
  if (c.three_d()) return c.max_depth_nodes();  // the theory of the 3D zones (app/assemble.cpp)
  if (c.fnpf) {
    for (const auto& z : c.fnpf->relaxation_zones)
      if (z.kind == ZoneType::generate) return -c.bed(0.5 * (z.x_min + z.x_max));
  }
  if (c.coupling.present && c.coupling.source == FarField::theory && !c.coupling.regions.empty()) {
    const auto& r = c.coupling.regions.front();
    return -c.bed(0.5 * (r[0] + r[1]));
  }
  if (c.sph.present && c.sph.wave_maker) return -c.bed(c.sph.wave_maker_x);
  return c.water_depth;
}

void check_case(Reader& reader, const Case& c) { Checker(reader, c).run(); }

std::string wave_key(const std::string& parameter) {
  if (parameter == "depth") return "water_depth";
  if (parameter == "g") return "gravity";
  if (parameter == "omega") return "waves.period";
  if (parameter == "f_min_factor") return "waves.f_min";
  if (parameter == "f_max_factor") return "waves.f_max";
  return "waves." + parameter;
}

std::unique_ptr<waves::WaveTheory> make_wave_theory(const Case& c, double depth) {
  if (!c.waves) throw InputError("waves", "this run needs a waves: section");
  try {
    return waves::make_wave_theory(*c.waves, depth, c.gravity);
  } catch (const ParameterError& e) {
    std::vector<Diagnostic> d;
    for (const auto& p : e.problems())
      d.push_back({"", 0, 0, wave_key(p.parameter),
                   fmt::format("the {} wave at depth {} m: {}", waves::to_string(c.waves->type),
                               depth, p.message)});
    throw InputError(std::move(d));
  }
}

}  // namespace hywave::io

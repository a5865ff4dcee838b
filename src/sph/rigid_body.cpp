#include "sph/rigid_body.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.hpp"

namespace hywave::sph {

const char* motion_name(Motion m) {
  switch (m) {
    case Motion::free: return "free";
    case Motion::heave: return "heave";
    case Motion::surge: return "surge";
    case Motion::pitch: return "pitch";
    case Motion::hinge: return "hinge";
    case Motion::prescribed: return "prescribed";
  }
  return "?";
}

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// what is wrong with which field of which body, and how to fix it
[[noreturn]] void fail(const RigidBodyConfig& c, const std::string& field, const std::string& message) {
  throw ParameterError(field, fmt::format("body '{}': {}", c.name, message));
}

bool finite(const Point2& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }

void validate_polygon(const RigidBodyConfig& c) {
  if (c.polygon.size() < 3)
    fail(c, "polygon", fmt::format("has {} points; a body needs a closed polygon of at least 3 "
                                   "(x, z) points, counter-clockwise, the first not repeated",
                                   c.polygon.size()));
  for (std::size_t k = 0; k < c.polygon.size(); ++k)
    if (!finite(c.polygon[k])) fail(c, fmt::format("polygon[{}]", k), "is not a finite (x, z) point");
  const PolygonProperties p = polygon_properties(c.polygon);
  if (p.area < 0.0)
    fail(c, "polygon", fmt::format("is clockwise (signed area {:.6g} m^2); list its points "
                                   "counter-clockwise (x right, z up), e.g. in reverse order",
                                   p.area));
  if (!(p.area > 0.0))
    fail(c, "polygon", "encloses no area (its points are on a line); give the body's outline");
}

void validate_mass(const RigidBodyConfig& c) {
  if (c.density.has_value() == c.mass.has_value())
    fail(c, c.mass ? "mass" : "density",
         c.mass ? "density and mass are both given; give one of them (mass = density * area)"
                : "needs a density [kg/m^3] or a mass [kg per metre width]");
  if (c.density && !(std::isfinite(*c.density) && *c.density > 0.0))
    fail(c, "density", fmt::format("is {} kg/m^3; it must be > 0 (water: 1000; a floating body "
                                   "is lighter)", *c.density));
  if (c.mass && !(std::isfinite(*c.mass) && *c.mass > 0.0))
    fail(c, "mass", fmt::format("is {} kg/m; it must be > 0 (per metre width)", *c.mass));
  if (c.inertia && !(std::isfinite(*c.inertia) && *c.inertia > 0.0))
    fail(c, "inertia", fmt::format("is {} kg m^2/m; it must be > 0, about the centre of gravity "
                                   "(or leave it out: the polygon's, of uniform density)",
                                   *c.inertia));
  if (c.centre_of_gravity && !finite(*c.centre_of_gravity))
    fail(c, "centre_of_gravity", "is not a finite (x, z) point");
}

void validate_pto(const RigidBodyConfig& c) {
  if (!c.pto) return;
  if (c.motion == Motion::free || c.motion == Motion::prescribed)
    fail(c, "pto", fmt::format("acts on one degree of freedom, but the motion is {}; use heave, "
                               "surge, pitch or hinge, or remove the pto",
                               motion_name(c.motion)));
  if (!(std::isfinite(c.pto->damping) && c.pto->damping >= 0.0))
    fail(c, "pto.damping", fmt::format("is {}; it must be >= 0 (a PTO absorbs power)", c.pto->damping));
  if (!(std::isfinite(c.pto->stiffness) && c.pto->stiffness >= 0.0))
    fail(c, "pto.stiffness", fmt::format("is {}; it must be >= 0 (a negative spring pushes the "
                                         "body away from its rest pose)", c.pto->stiffness));
}

void validate_moorings(const RigidBodyConfig& c) {
  for (std::size_t k = 0; k < c.moorings.size(); ++k) {
    const Mooring& m = c.moorings[k];
    const std::string at = fmt::format("moorings[{}]", k);
    if (!finite(m.anchor)) fail(c, at + ".anchor", "is not a finite (x, z) point");
    if (!finite(m.fairlead)) fail(c, at + ".fairlead", "is not a finite (x, z) point");
    if (!(std::isfinite(m.stiffness) && m.stiffness >= 0.0))
      fail(c, at + ".stiffness", fmt::format("is {} N/m per m; a line's stiffness must be >= 0",
                                             m.stiffness));
    if (!(std::isfinite(m.rest_length) && m.rest_length >= 0.0))
      fail(c, at + ".rest_length", fmt::format("is {} m; it must be >= 0 (the unstretched length)",
                                               m.rest_length));
  }
}

void validate_harmonics(const RigidBodyConfig& c, const std::vector<Harmonic>& h, const char* coord) {
  for (std::size_t k = 0; k < h.size(); ++k) {
    const std::string at = fmt::format("prescribed.{}[{}]", coord, k);
    if (!(std::isfinite(h[k].period) && h[k].period > 0.0))
      fail(c, at + ".period", fmt::format("is {} s; a harmonic's period must be > 0", h[k].period));
    if (!std::isfinite(h[k].amplitude) || !std::isfinite(h[k].phase))
      fail(c, at, "amplitude and phase must be finite");
  }
}

void validate_table(const RigidBodyConfig& c, const MotionTable& t) {
  const std::size_t n = t.t.size();
  if (t.x.size() != n || t.z.size() != n || t.theta.size() != n)
    fail(c, "prescribed.table", "needs the same number of t, x, z and theta values");
  if (n < 2) fail(c, "prescribed.table", fmt::format("has {} row(s); it needs at least 2", n));
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(t.t[k]) || !std::isfinite(t.x[k]) || !std::isfinite(t.z[k]) ||
        !std::isfinite(t.theta[k]))
      fail(c, "prescribed.table", fmt::format("row {} is not finite", k + 1));
    if (k > 0 && !(t.t[k] > t.t[k - 1]))
      fail(c, "prescribed.table", fmt::format("t must increase: row {} has t = {} after {}; sort "
                                              "the rows by time, without repeats",
                                              k + 1, t.t[k], t.t[k - 1]));
  }
}

void validate_prescribed(const RigidBodyConfig& c) {
  const PrescribedMotion& p = c.prescribed;
  const bool harmonics = !p.x.empty() || !p.z.empty() || !p.theta.empty();
  if (c.motion != Motion::prescribed) {
    if (harmonics || !p.table.empty())
      fail(c, "prescribed", fmt::format("is given but the motion is {}; set motion: prescribed "
                                        "or remove it", motion_name(c.motion)));
    return;
  }
  if (harmonics && !p.table.empty())
    fail(c, "prescribed", "has both harmonics and a table; give one of them");
  if (!harmonics && p.table.empty())
    fail(c, "prescribed", "needs harmonics (x, z, theta) or a table of t, x, z, theta (a body "
                          "that never moves is a structure)");
  validate_harmonics(c, p.x, "x");
  validate_harmonics(c, p.z, "z");
  validate_harmonics(c, p.theta, "theta");
  if (!p.table.empty()) validate_table(c, p.table);
}

void validate_motion(const RigidBodyConfig& c) {
  if (c.motion == Motion::hinge && !c.hinge)
    fail(c, "hinge", "is missing: a hinge motion turns about a fixed point; give hinge: {x, z}");
  if (c.motion != Motion::hinge && c.hinge)
    fail(c, "hinge", fmt::format("is given but the motion is {}; set motion: hinge or remove it",
                                 motion_name(c.motion)));
  if (c.hinge && !finite(*c.hinge)) fail(c, "hinge", "is not a finite (x, z) point");
  const InitialMotion& i = c.initial;
  const double all[6] = {i.dx, i.dz, i.theta, i.u, i.w, i.omega};
  for (double v : all)
    if (!std::isfinite(v)) fail(c, "initial", "its displacements and velocities must be finite");
  // which of (dx, dz, theta) / (u, w, omega) the motion lets move
  bool free_x = false, free_z = false, free_t = false;
  switch (c.motion) {
    case Motion::free: free_x = free_z = free_t = true; break;
    case Motion::heave: free_z = true; break;
    case Motion::surge: free_x = true; break;
    case Motion::pitch:
    case Motion::hinge: free_t = true; break;
    case Motion::prescribed: break;
  }
  if ((!free_x && (i.dx != 0.0 || i.u != 0.0)) || (!free_z && (i.dz != 0.0 || i.w != 0.0)) ||
      (!free_t && (i.theta != 0.0 || i.omega != 0.0)))
    fail(c, "initial", fmt::format("moves a degree of freedom that the {} motion holds fixed; "
                                   "give only {}", motion_name(c.motion),
                                   c.motion == Motion::heave   ? "dz and w"
                                   : c.motion == Motion::surge ? "dx and u"
                                   : c.motion == Motion::prescribed ? "nothing (the kinematics start it)"
                                                               : "theta and omega"));
  const AddedMass& a = c.added_mass;
  if (!(a.surge >= 0.0 && a.heave >= 0.0 && a.pitch >= 0.0) || !std::isfinite(a.surge + a.heave + a.pitch))
    fail(c, "added_mass", "its surge, heave and pitch estimates must be finite and >= 0 (0: none)");
}

double harmonics_value(const std::vector<Harmonic>& h, double t, double& rate, double& accel) {
  double v = 0.0;
  rate = accel = 0.0;
  for (const Harmonic& k : h) {
    const double om = kTwoPi / k.period, arg = om * t + k.phase;
    const double s = std::sin(arg), c = std::cos(arg);
    v += k.amplitude * s;
    rate += k.amplitude * om * c;
    accel -= k.amplitude * om * om * s;
  }
  return v;
}

// The table's row segment at t (linear, held outside): the displacement and its rate
void table_value(const MotionTable& tab, double t, double out[3], double rate[3]) {
  const std::vector<double>* col[3] = {&tab.x, &tab.z, &tab.theta};
  const std::size_t n = tab.t.size();
  if (t <= tab.t.front() || t >= tab.t.back()) {
    const std::size_t k = t <= tab.t.front() ? 0 : n - 1;
    for (int j = 0; j < 3; ++j) out[j] = (*col[j])[k], rate[j] = 0.0;
    return;
  }
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(tab.t.begin(), tab.t.end(), t) -
                                                 tab.t.begin()) - 1;
  const double dt = tab.t[k + 1] - tab.t[k], f = (t - tab.t[k]) / dt;
  for (int j = 0; j < 3; ++j) {
    const double a = (*col[j])[k], b = (*col[j])[k + 1];
    out[j] = a + f * (b - a);
    rate[j] = (b - a) / dt;
  }
}

bool parse_number(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const char* b = s.data();
  if (b != end && *b == '+') ++b;  // from_chars takes no leading '+'
  const auto r = std::from_chars(b, end, v);
  return r.ec == std::errc() && r.ptr == end;
}

}  // namespace

PolygonProperties polygon_properties(const std::vector<Point2>& p) {
  PolygonProperties out;
  const std::size_t n = p.size();
  if (n < 3) return out;
  // area and centroid from the first point (conditioning away from the origin)
  const double ox = p[0][0], oz = p[0][1];
  double a2 = 0.0, sx = 0.0, sz = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double xi = p[k][0] - ox, zi = p[k][1] - oz;
    const double xj = p[(k + 1) % n][0] - ox, zj = p[(k + 1) % n][1] - oz;
    const double c = xi * zj - xj * zi;
    a2 += c, sx += c * (xi + xj), sz += c * (zi + zj);
  }
  out.area = 0.5 * a2;
  if (a2 == 0.0) return out;
  const double cx = sx / (3.0 * a2), cz = sz / (3.0 * a2);  // sum c (r_i + r_j) / (6 A)
  out.centroid = {ox + cx, oz + cz};
  double j12 = 0.0;  // 12 J_c, the points from the centroid
  for (std::size_t k = 0; k < n; ++k) {
    const double xi = p[k][0] - out.centroid[0], zi = p[k][1] - out.centroid[1];
    const double xj = p[(k + 1) % n][0] - out.centroid[0], zj = p[(k + 1) % n][1] - out.centroid[1];
    const double c = xi * zj - xj * zi;
    j12 += c * (xi * xi + xi * xj + xj * xj + zi * zi + zi * zj + zj * zj);
  }
  out.polar_moment = j12 / 12.0;
  return out;
}

void validate_rigid_body(const RigidBodyConfig& c) {
  validate_polygon(c);
  validate_mass(c);
  validate_motion(c);
  validate_pto(c);
  validate_moorings(c);
  validate_prescribed(c);
}

MassProperties mass_properties(const RigidBodyConfig& c) {
  validate_rigid_body(c);
  const PolygonProperties p = polygon_properties(c.polygon);
  MassProperties m;
  m.mass = c.mass ? *c.mass : *c.density * p.area;
  m.cg = c.centre_of_gravity ? *c.centre_of_gravity : p.centroid;
  const double rho = m.mass / p.area;  // the uniform body's density
  const double dx = m.cg[0] - p.centroid[0], dz = m.cg[1] - p.centroid[1];
  m.inertia = c.inertia ? *c.inertia : rho * (p.polar_moment + p.area * (dx * dx + dz * dz));
  return m;
}

MotionTable parse_motion_table(const std::string& text, const std::string& source) {
  MotionTable tab;
  std::istringstream in(text);
  std::string line;
  bool header_allowed = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string raw = line;
    line = line.substr(0, line.find('#'));
    std::replace(line.begin(), line.end(), ',', ' ');
    std::replace(line.begin(), line.end(), '\t', ' ');
    std::replace(line.begin(), line.end(), '\r', ' ');
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string s; fields >> s;) f.push_back(s);
    if (f.empty()) continue;
    double v[4];
    bool numeric = f.size() == 4;
    for (std::size_t k = 0; numeric && k < 4; ++k) numeric = parse_number(f[k], v[k]);
    double first;
    if (!numeric && header_allowed && !parse_number(f[0], first)) {
      header_allowed = false;  // one header line: t, x, z, theta
      continue;
    }
    header_allowed = false;
    if (!numeric)
      throw ParameterError("prescribed.table",
                           fmt::format("{}:{}: expected 4 numbers t, x, z, theta (comma or space "
                                       "separated), found '{}'", source, number, raw));
    tab.t.push_back(v[0]), tab.x.push_back(v[1]), tab.z.push_back(v[2]), tab.theta.push_back(v[3]);
  }
  return tab;
}

AddedMass added_mass_estimate(const std::vector<Point2>& polygon, double rho0) {
  if (polygon.empty()) return {};
  double x0 = polygon[0][0], x1 = x0, z0 = polygon[0][1], z1 = z0;
  for (const Point2& p : polygon) {
    x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
    z0 = std::min(z0, p[1]), z1 = std::max(z1, p[1]);
  }
  const double pi = 0.5 * kTwoPi, b = x1 - x0, h = z1 - z0, a = 0.5 * std::max(b, h);
  return AddedMass{rho0 * pi * h * h / 8.0, rho0 * pi * b * b / 8.0, rho0 * pi * a * a * a * a / 16.0};
}

Load moment_moved(const Load& l, const Point2& from, const Point2& to) {
  return Load{l.fx, l.fz, l.my + (from[1] - to[1]) * l.fx - (from[0] - to[0]) * l.fz};
}

RigidBody::RigidBody(RigidBodyConfig config, double gx, double gz)
    : cfg_(std::move(config)), gx_(gx), gz_(gz) {
  const MassProperties m = mass_properties(cfg_);  // validates
  mass_ = m.mass, inertia_ = m.inertia, cg0_ = m.cg;
  if (cfg_.hinge) {
    const double dx = cg0_[0] - (*cfg_.hinge)[0], dz = cg0_[1] - (*cfg_.hinge)[1];
    inertia_hinge_ = inertia_ + mass_ * (dx * dx + dz * dz);  // parallel-axis theorem
  }
  const InitialMotion& i = cfg_.initial;
  s_ = RigidBodyState{cg0_[0] + i.dx, cg0_[1] + i.dz, i.theta, i.u, i.w, i.omega};
  if (cfg_.motion == Motion::hinge) place_on_hinge();
  if (cfg_.motion == Motion::prescribed) set_prescribed(0.0);
}

double RigidBody::rotational_inertia() const {
  return cfg_.motion == Motion::hinge ? inertia_hinge_ : inertia_;
}

Point2 RigidBody::to_world(const Point2& p0) const {
  const double c = std::cos(s_.theta), s = std::sin(s_.theta);
  const double dx = p0[0] - cg0_[0], dz = p0[1] - cg0_[1];
  return {s_.x + c * dx + s * dz, s_.z - s * dx + c * dz};  // r_cg + R(theta) (p0 - r_cg(0))
}

Point2 RigidBody::to_body(const Point2& r) const {
  const double c = std::cos(s_.theta), s = std::sin(s_.theta);
  const double dx = r[0] - s_.x, dz = r[1] - s_.z;
  return {cg0_[0] + c * dx - s * dz, cg0_[1] + s * dx + c * dz};  // R^T (r - r_cg) + r_cg(0)
}

Point2 RigidBody::velocity_at(const Point2& r) const {
  return {s_.u + s_.omega * (r[1] - s_.z), s_.w - s_.omega * (r[0] - s_.x)};
}

Point2 RigidBody::acceleration_at(const Point2& r) const {
  const double dx = r[0] - s_.x, dz = r[1] - s_.z, w2 = s_.omega * s_.omega;
  return {accel_[0] + accel_[2] * dz - w2 * dx, accel_[1] - accel_[2] * dx - w2 * dz};
}

std::vector<Point2> RigidBody::polygon_now() const {
  std::vector<Point2> out;
  out.reserve(cfg_.polygon.size());
  for (const Point2& p : cfg_.polygon) out.push_back(to_world(p));
  return out;
}

Load RigidBody::gravity_load() const { return Load{mass_ * gx_, mass_ * gz_, 0.0}; }

Load RigidBody::mooring_load() const {
  Load l;
  for (const Mooring& m : cfg_.moorings) {
    const Point2 f = to_world(m.fairlead);
    const double dx = m.anchor[0] - f[0], dz = m.anchor[1] - f[1], L = std::hypot(dx, dz);
    if (!(L > m.rest_length) || L == 0.0) continue;  // slack
    const double T = m.stiffness * (L - m.rest_length);
    const double fx = T * dx / L, fz = T * dz / L;  // towards the anchor
    l.fx += fx, l.fz += fz;
    l.my += (f[1] - s_.z) * fx - (f[0] - s_.x) * fz;
  }
  return l;
}

std::vector<double> RigidBody::mooring_tensions() const {
  std::vector<double> t;
  t.reserve(cfg_.moorings.size());
  for (const Mooring& m : cfg_.moorings) {
    const Point2 f = to_world(m.fairlead);
    const double L = std::hypot(m.anchor[0] - f[0], m.anchor[1] - f[1]);
    t.push_back(L > m.rest_length ? m.stiffness * (L - m.rest_length) : 0.0);
  }
  return t;
}

int RigidBody::pto_dof() const {
  if (!cfg_.pto) return -1;
  switch (cfg_.motion) {
    case Motion::surge: return 0;
    case Motion::heave: return 1;
    case Motion::pitch:
    case Motion::hinge: return 2;
    default: return -1;
  }
}

double RigidBody::pto_displacement() const {
  switch (cfg_.motion) {
    case Motion::surge: return s_.x - cg0_[0];
    case Motion::heave: return s_.z - cg0_[1];
    case Motion::pitch:
    case Motion::hinge: return s_.theta;
    default: return 0.0;
  }
}

double RigidBody::pto_rate() const {
  switch (cfg_.motion) {
    case Motion::surge: return s_.u;
    case Motion::heave: return s_.w;
    case Motion::pitch:
    case Motion::hinge: return s_.omega;
    default: return 0.0;
  }
}

void RigidBody::set_prescribed(double t) {
  const PrescribedMotion& p = cfg_.prescribed;
  double d[3], rate[3], acc[3] = {0.0, 0.0, 0.0};
  if (!p.table.empty()) {
    table_value(p.table, t, d, rate);  // piecewise linear: no acceleration within a segment
  } else {
    d[0] = harmonics_value(p.x, t, rate[0], acc[0]);
    d[1] = harmonics_value(p.z, t, rate[1], acc[1]);
    d[2] = harmonics_value(p.theta, t, rate[2], acc[2]);
  }
  s_ = RigidBodyState{cg0_[0] + d[0], cg0_[1] + d[1], d[2], rate[0], rate[1], rate[2]};
  accel_ = {acc[0], acc[1], acc[2]};
}

void RigidBody::place_on_hinge() {
  const Point2& h = *cfg_.hinge;
  const double c = std::cos(s_.theta), s = std::sin(s_.theta);
  const double dx = cg0_[0] - h[0], dz = cg0_[1] - h[1];
  s_.x = h[0] + c * dx + s * dz;  // r_h + R(theta) (r_cg(0) - r_h): on the circle
  s_.z = h[1] - s * dx + c * dz;
  s_.u = s_.omega * (s_.z - h[1]);  // omega y^ x (r_cg - r_h)
  s_.w = -s_.omega * (s_.x - h[0]);
}

void RigidBody::drift(double h) {
  t_ += h;
  switch (cfg_.motion) {
    case Motion::prescribed: set_prescribed(t_); return;
    case Motion::free:
      s_.x += h * s_.u, s_.z += h * s_.w, s_.theta += h * s_.omega;
      return;
    case Motion::heave: s_.z += h * s_.w; return;
    case Motion::surge: s_.x += h * s_.u; return;
    case Motion::pitch: s_.theta += h * s_.omega; return;
    case Motion::hinge:
      s_.theta += h * s_.omega;
      place_on_hinge();
      return;
  }
}

double RigidBody::generalised_force(int dof, const Load& f) const {
  if (dof == 0) return f.fx;
  if (dof == 1) return f.fz;
  if (cfg_.motion != Motion::hinge) return f.my;
  const Point2& h = *cfg_.hinge;  // the moment about the hinge
  return f.my + (s_.z - h[1]) * f.fx - (s_.x - h[0]) * f.fz;
}

double RigidBody::generalised_inertia(int dof) const { return dof < 2 ? mass_ : rotational_inertia(); }

double RigidBody::added_mass(int dof) const {
  const AddedMass& a = cfg_.added_mass;
  return dof == 0 ? a.surge : dof == 1 ? a.heave : a.pitch;
}

// (M + m~) (v' - v) = dt (Q - k q - c (v + v')/2 + m~ a_last), solved for v' (linear)
double RigidBody::kick_dof(int dof, double dt, double Q, double& v) {
  const double ma = added_mass(dof), M = generalised_inertia(dof) + ma;
  double c = 0.0, k = 0.0, q = 0.0;
  if (dof == pto_dof()) c = cfg_.pto->damping, k = cfg_.pto->stiffness, q = pto_displacement();
  const double v_new = ((M - 0.5 * c * dt) * v + dt * (Q - k * q + ma * accel_[dof])) / (M + 0.5 * c * dt);
  const double vbar = 0.5 * (v + v_new);
  stabilisation_work_ += ma * (accel_[dof] - (v_new - v) / dt) * vbar * dt;  // m~ (a^{k-1} - a^k) vbar dt
  v = v_new;
  return (c * vbar + k * q) * vbar;  // -Q_pto vbar
}

void RigidBody::kick(double dt, const Load& fluid) {
  if (!(dt > 0.0)) throw std::invalid_argument("RigidBody::kick: dt must be > 0");
  fluid_ = fluid;
  pto_power_ = 0.0;
  for (int j = 0; j < 3; ++j) fluid_impulse_[j] += dt * (j == 0 ? fluid.fx : j == 1 ? fluid.fz : fluid.my);
  if (cfg_.motion == Motion::prescribed) {  // the loads only reported (and their work)
    fluid_work_ += dt * (fluid.fx * s_.u + fluid.fz * s_.w + fluid.my * s_.omega);
    return;
  }
  Load total = fluid;
  total += gravity_load();
  total += mooring_load();
  const double u0 = s_.u, w0 = s_.w, om0 = s_.omega;
  double power = 0.0;
  switch (cfg_.motion) {
    case Motion::free:
      kick_dof(0, dt, generalised_force(0, total), s_.u);
      kick_dof(1, dt, generalised_force(1, total), s_.w);
      kick_dof(2, dt, generalised_force(2, total), s_.omega);
      break;
    case Motion::surge: power = kick_dof(0, dt, generalised_force(0, total), s_.u); break;
    case Motion::heave: power = kick_dof(1, dt, generalised_force(1, total), s_.w); break;
    case Motion::pitch: power = kick_dof(2, dt, generalised_force(2, total), s_.omega); break;
    case Motion::hinge:
      power = kick_dof(2, dt, generalised_force(2, total), s_.omega);
      place_on_hinge();  // the cg's velocity from omega
      break;
    case Motion::prescribed: break;
  }
  accel_ = {(s_.u - u0) / dt, (s_.w - w0) / dt, (s_.omega - om0) / dt};
  // the fluid's power at the kick's mean velocity (hinge: = m_h omega-bar, u = omega (z - z_h)
  // at one pose), the kinetic energy's share of it exactly
  fluid_work_ += 0.5 * dt * (fluid.fx * (u0 + s_.u) + fluid.fz * (w0 + s_.w) + fluid.my * (om0 + s_.omega));
  pto_power_ = power;
  pto_work_ += power * dt;
}

void RigidBody::substep(double dt, const std::function<Load(const RigidBody&)>& fluid) {
  drift(0.5 * dt);
  kick(dt, fluid ? fluid(*this) : Load{});
  drift(0.5 * dt);
}

BodyEnergy RigidBody::energy() const {
  BodyEnergy e;
  e.kinetic = 0.5 * mass_ * (s_.u * s_.u + s_.w * s_.w) + 0.5 * inertia_ * s_.omega * s_.omega;
  e.potential = -mass_ * (gx_ * (s_.x - cg0_[0]) + gz_ * (s_.z - cg0_[1]));
  const std::vector<double> T = mooring_tensions();
  for (std::size_t k = 0; k < T.size(); ++k)  // k (L - L0)^2 / 2 = T^2 / (2 k)
    if (cfg_.moorings[k].stiffness > 0.0) e.mooring += 0.5 * T[k] * T[k] / cfg_.moorings[k].stiffness;
  if (cfg_.pto) {
    const double q = pto_displacement();
    e.pto_spring = 0.5 * cfg_.pto->stiffness * q * q;
  }
  return e;
}

BodyOutput RigidBody::output() const {
  BodyOutput o;
  o.t = t_;
  o.x = s_.x, o.z = s_.z, o.theta = s_.theta, o.u = s_.u, o.w = s_.w, o.omega = s_.omega;
  o.fx = fluid_.fx, o.fz = fluid_.fz, o.my = fluid_.my;
  o.pto_power = pto_power_;
  o.tensions = mooring_tensions();
  return o;
}

void RigidBody::serialize(Archive& a) {
  a.section("sph.rigid_body");
  std::string name = cfg_.name;
  a(name);
  if (a.loading() && name != cfg_.name)
    throw ArchiveError("checkpoint layout: expected body '" + cfg_.name + "', found '" +
                       name.substr(0, 64) + "'");
  a.expect(static_cast<std::uint64_t>(cfg_.moorings.size()), "the body's mooring count");
  a(t_);
  a(s_.x), a(s_.z), a(s_.theta), a(s_.u), a(s_.w), a(s_.omega);
  a(accel_[0]), a(accel_[1]), a(accel_[2]);
  a(fluid_.fx), a(fluid_.fz), a(fluid_.my);
  a(pto_power_), a(pto_work_), a(stabilisation_work_), a(fluid_work_);
  a(fluid_impulse_[0]), a(fluid_impulse_[1]), a(fluid_impulse_[2]);
}

}  // namespace hywave::sph

#include "app/bodies_config.hpp"

#include <fmt/format.h>

#include <string>

#include "core/error.hpp"

namespace hywave {

namespace {

sph::Motion model_motion(io::BodyMotion m) {
  switch (m) {
    case io::BodyMotion::free: return sph::Motion::free;
    case io::BodyMotion::heave: return sph::Motion::heave;
    case io::BodyMotion::surge: return sph::Motion::surge;
    case io::BodyMotion::pitch: return sph::Motion::pitch;
    case io::BodyMotion::hinge: return sph::Motion::hinge;
    case io::BodyMotion::prescribed: return sph::Motion::prescribed;
  }
  return sph::Motion::free;
}

std::vector<sph::Harmonic> model_harmonics(const std::vector<io::BodyHarmonic>& h) {
  std::vector<sph::Harmonic> out;
  for (const auto& a : h) out.push_back({a.amplitude, a.period, a.phase});
  return out;
}

// The case key of a field the model names (sph/rigid_body.cpp: "pto.damping",
// "prescribed.x[0].period", "prescribed.table", "hinge", ...)
std::string body_key(std::size_t i, const std::string& field) {
  const std::string at = fmt::format("bodies[{}]", i);
  if (field.rfind("prescribed.table", 0) == 0) return at + ".motion.file";
  if (field.rfind("prescribed", 0) == 0) return at + ".motion" + field.substr(std::string("prescribed").size());
  if (field == "hinge") return at + ".motion";
  return at + "." + field;
}

}  // namespace

sph::RigidBodyConfig rigid_body_config(const io::Body& b, std::size_t i, double rho0) {
  sph::RigidBodyConfig m;
  m.name = b.name;
  m.polygon = b.polygon;
  m.density = b.density;
  m.mass = b.mass;
  m.inertia = b.inertia;
  m.centre_of_gravity = b.centre_of_gravity;
  m.motion = model_motion(b.motion);
  if (b.motion == io::BodyMotion::hinge) m.hinge = b.hinge;
  m.prescribed.x = model_harmonics(b.prescribed_x);
  m.prescribed.z = model_harmonics(b.prescribed_z);
  m.prescribed.theta = model_harmonics(b.prescribed_theta);
  for (const auto& row : b.motion_table) {
    m.prescribed.table.t.push_back(row[0]);
    m.prescribed.table.x.push_back(row[1]);
    m.prescribed.table.z.push_back(row[2]);
    m.prescribed.table.theta.push_back(row[3]);
  }
  if (b.pto) m.pto = sph::LinearPto{b.pto_damping, b.pto_stiffness};
  for (const auto& l : b.moorings) m.moorings.push_back({l.anchor, l.fairlead, l.stiffness, l.rest_length});
  m.initial = {b.initial_displacement[0], b.initial_displacement[1], b.initial_displacement[2],
               b.initial_velocity[0],     b.initial_velocity[1],     b.initial_velocity[2]};
  m.added_mass = b.added_mass_auto ? sph::added_mass_estimate(b.polygon, rho0)
                                   : sph::AddedMass{b.added_mass[0], b.added_mass[1], b.added_mass[2]};
  try {
    sph::validate_rigid_body(m);
  } catch (const ParameterError& e) {
    std::vector<Diagnostic> d;
    for (const auto& p : e.problems()) d.push_back({"", 0, 0, body_key(i, p.parameter), p.message});
    throw InputError(std::move(d));
  }
  return m;
}

std::vector<sph::RigidBodyConfig> rigid_body_configs(const io::Case& c) {
  std::vector<sph::RigidBodyConfig> out;
  for (std::size_t i = 0; i < c.bodies.size(); ++i) out.push_back(rigid_body_config(c.bodies[i], i, c.rho0));
  return out;
}

void refuse_unsimulated_bodies(const io::Case& c) {
  if (c.bodies.empty()) return;
  throw InputError("bodies",
                   fmt::format("the case has {} moving or floating bod{} ('{}'{}): bodies are read and checked "
                               "(hywave check) but not yet simulated, since the SPH's moving ghosts are not "
                               "built; remove bodies to run the case, or make a fixed one a structure",
                               c.bodies.size(), c.bodies.size() == 1 ? "y" : "ies", c.bodies.front().name,
                               c.bodies.size() > 1 ? ", ..." : ""));
}

}  // namespace hywave

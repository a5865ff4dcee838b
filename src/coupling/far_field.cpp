#include "coupling/far_field.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "io/case.hpp"
#include "waves/ramp.hpp"

namespace hywave::coupling {

TheoryFarField::TheoryFarField(std::unique_ptr<waves::WaveTheory> theory, double ramp_time)
    : theory_(std::move(theory)), ramp_time_(ramp_time) {}

double TheoryFarField::eta(double x, double t) const {
  return waves::ramp(t, ramp_time_) * theory_->eta(x, t);
}

waves::Velocity TheoryFarField::velocity(double x, double z, double t) const {
  const double r = waves::ramp(t, ramp_time_);
  waves::Velocity v = theory_->velocity(x, z, t);
  v.u *= r;
  v.w *= r;
  return v;
}

waves::Velocity UniformCurrent::velocity(double, double, double t) const {
  return {waves::ramp(t, ramp_time_) * U_, 0.0};
}

std::unique_ptr<FarField> make_analytic_far_field(const io::Case& c, double depth) {
  const std::string& s = c.coupling.source;
  const double ramp = c.coupling.ramp_time;
  if (s == "still") return std::make_unique<StillWater>();
  if (s == "current") return std::make_unique<UniformCurrent>(c.coupling.current, std::max(0.0, ramp));
  if (s == "theory") {
    if (!c.waves) throw InputError("coupling.source", "source 'theory' needs a waves: section");
    return std::make_unique<TheoryFarField>(waves::make_wave_theory(*c.waves, depth, c.gravity),
                                            ramp >= 0.0 ? ramp : c.ramp_time);
  }
  throw InputError("coupling.source",
                   "source '" + s + "' is not an analytic far field (theory, still or current)");
}

}  // namespace hywave::coupling

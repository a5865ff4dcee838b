#include "coupling/far_field.hpp"

#include <algorithm>

#include "core/error.hpp"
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

}  // namespace hywave::coupling

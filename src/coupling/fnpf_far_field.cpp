#include "coupling/fnpf_far_field.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace hywave::coupling {

FnpfFarField::FnpfFarField(std::vector<const fnpf::Tank*> tanks) : tanks_(std::move(tanks)) {
  if (tanks_.empty()) throw std::invalid_argument("FnpfFarField: no FNPF tank");
}

void FnpfFarField::record(double t) {
  if (!newer_.empty() && t <= newer_.front().t)
    throw std::logic_error("FnpfFarField::record: time must increase");
  older_ = std::move(newer_);
  newer_.clear();
  for (const fnpf::Tank* k : tanks_) newer_.push_back(k->kinematics(t));
}

double FnpfFarField::theta(double t) const {
  if (older_.empty()) return 1.0;
  const double t0 = older_.front().t, t1 = newer_.front().t;
  return std::clamp((t - t0) / (t1 - t0), 0.0, 2.0);
}

int FnpfFarField::tank_of(double x) const {
  for (std::size_t k = 0; k < tanks_.size(); ++k)
    if (tanks_[k]->contains(x)) return static_cast<int>(k);
  throw std::out_of_range(fmt::format(
      "the SPH asked the FNPF far field at x = {} m, outside every FNPF domain", x));
}

double FnpfFarField::eta(double x, double t) const {
  if (newer_.empty()) throw std::logic_error("FnpfFarField: no state recorded");
  const int k = tank_of(x);
  const double th = theta(t);
  const double e1 = tanks_[k]->eta_at(x, newer_[k].eta);
  if (older_.empty()) return e1;
  return (1.0 - th) * tanks_[k]->eta_at(x, older_[k].eta) + th * e1;
}

waves::Velocity FnpfFarField::velocity(double x, double z, double t) const {
  if (newer_.empty()) throw std::logic_error("FnpfFarField: no state recorded");
  const int k = tank_of(x);
  const double th = theta(t);
  waves::Velocity v;
  tanks_[k]->velocity_at(x, z, newer_[k], v.u, v.w);
  if (older_.empty()) return v;
  waves::Velocity o;
  tanks_[k]->velocity_at(x, z, older_[k], o.u, o.w);
  return {(1.0 - th) * o.u + th * v.u, (1.0 - th) * o.w + th * v.w};
}

}  // namespace hywave::coupling

#include "coupling/fnpf_far_field.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

#include "core/error.hpp"

namespace hywave::coupling {

FnpfFarField::FnpfFarField(std::vector<fnpf::Tank*> tanks) : tanks_(std::move(tanks)) {
  if (tanks_.empty()) throw std::invalid_argument("FnpfFarField: no FNPF tank");
}

void FnpfFarField::record(double t) {
  if (!newer_.empty() && t <= newer_.front().t)
    throw std::logic_error("FnpfFarField::record: time must increase");
  older_ = std::move(newer_);
  newer_.clear();
  for (fnpf::Tank* k : tanks_) newer_.push_back(k->kinematics(t));
  at_.resize(tanks_.size());
  at_valid_.assign(tanks_.size(), 0);
}

const fnpf::Tank::Kinematics& FnpfFarField::state_at(int k, double t) const {
  if (newer_.empty()) throw std::logic_error("FnpfFarField: no state recorded");
  if (older_.empty()) return newer_[k];
  fnpf::Tank::Kinematics& a = at_[k];
  if (at_valid_[k] && a.t == t) return a;
  const double th = theta(t);
  const auto& o = older_[k];
  const auto& n = newer_[k];
  auto blend = [th](const std::vector<double>& x0, const std::vector<double>& x1,
                    std::vector<double>& out) {
    out.resize(x1.size());
    for (std::size_t q = 0; q < x1.size(); ++q) out[q] = (1.0 - th) * x0[q] + th * x1[q];
  };
  blend(o.eta, n.eta, a.eta);
  blend(o.u, n.u, a.u);
  blend(o.w, n.w, a.w);
  a.t = t;
  at_valid_[k] = 1;
  return a;
}

double FnpfFarField::theta(double t) const {
  if (older_.empty()) return 1.0;
  const double t0 = older_.front().t, t1 = newer_.front().t;
  return std::clamp((t - t0) / (t1 - t0), 0.0, 2.0);
}

int FnpfFarField::tank_of(double x) const {
  for (std::size_t k = 0; k < tanks_.size(); ++k)
    if (tanks_[k]->contains(x)) return static_cast<int>(k);
  throw UnstableError("an open-boundary particle left the FNPF far field", 0.0,
                      fmt::format("x = {} m, outside every FNPF domain", x),
                      "a smaller time step (time.cfl), or a finer SPH resolution near the open "
                      "boundary");
}

void FnpfFarField::prepare(double t) const {
  for (std::size_t k = 0; k < tanks_.size(); ++k) state_at(static_cast<int>(k), t);
}

double FnpfFarField::eta(double x, double t) const {
  const int k = tank_of(x);
  return tanks_[k]->eta_at(x, state_at(k, t).eta);  // linear in eta: exactly the blend
}

waves::Velocity FnpfFarField::velocity(double x, double z, double t) const {
  const int k = tank_of(x);
  waves::Velocity v;
  tanks_[k]->velocity_at(x, z, state_at(k, t), v.u, v.w);
  return v;
}

}  // namespace hywave::coupling

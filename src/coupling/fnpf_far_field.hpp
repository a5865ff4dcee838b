#pragma once
// The FNPF tanks as the far field of the SPH (paper §4.3, docs/design.md §4 step 1): eta^F and
// (u^F, w^F) at particle positions with the tanks' fourth-order kinematics (P33-P36; above
// the computed surface the surface value). The coupler records the tanks' state after each
// FNPF step; between the last two records the far field is linear in time, so that the SPH
// can take several steps per FNPF step (multi-rate), and past the newest record it is
// extrapolated linearly for at most one more record interval (one-dt stepping: the SPH
// step from t to t + dt is taken before the FNPF's, and asks for t + dt/2 and t + dt).
// The state at a time t is blended once (nodal eta, u, w) and kept until another t is
// asked for: the open boundary asks for two times per SPH step, at thousands of points.
// Concurrent queries are safe after prepare(t) for that t.
#include <vector>

#include "coupling/far_field.hpp"
#include "fnpf/tank.hpp"

namespace hywave::coupling {

class FnpfFarField final : public FarField {
 public:
  explicit FnpfFarField(std::vector<fnpf::Tank*> tanks);
  // The tanks' present states become the newest record, at time t.
  void record(double t);
  double newest_time() const { return newer_.empty() ? 0.0 : newer_.front().t; }
  double eta(double x, double t) const override;
  waves::Velocity velocity(double x, double z, double t) const override;
  void prepare(double t) const override;
  // Checkpoint: the two records (the blend cache is rebuilt on demand)
  void serialize(Archive& a) {
    a.section("coupling.far_field");
    a.expect(static_cast<std::uint64_t>(tanks_.size()), "the FNPF domains");
    for (auto* v : {&older_, &newer_}) {
      a(*v);
    }
    if (a.loading()) at_valid_.assign(at_valid_.size(), 0);
  }

 private:
  int tank_of(double x) const;  // the first tank whose domain holds x; throws if none
  double theta(double t) const;  // weight of the newest record at time t
  const fnpf::Tank::Kinematics& state_at(int k, double t) const;  // tank k at time t

  std::vector<fnpf::Tank*> tanks_;
  std::vector<fnpf::Tank::Kinematics> older_, newer_;  // per tank
  mutable std::vector<fnpf::Tank::Kinematics> at_;      // per tank, blended at at_[k].t
  mutable std::vector<char> at_valid_;
};

}  // namespace hywave::coupling

#include "coupling/two_way.hpp"

#include <stdexcept>

namespace hywave::coupling {

TwoWayCoupling::TwoWayCoupling(sph::Flume& flume, std::vector<fnpf::Tank*> tanks,
                               std::shared_ptr<FnpfFarField> far, double fnpf_dt,
                               double feedback_smoothing, FeedbackKind feedback)
    : flume_(flume),
      tanks_(std::move(tanks)),
      far_(std::move(far)),
      feedback_(feedback_smoothing, feedback),
      fnpf_dt_(fnpf_dt) {
  if (!far_ || tanks_.empty()) throw std::invalid_argument("TwoWayCoupling: no FNPF");
  t_fnpf_ = flume_.time();
  last_feedback_ = t_fnpf_;
  far_->record(t_fnpf_);
}

double TwoWayCoupling::step(double t_stop) {
  const double t = flume_.time();
  const double eps = 1e-12 * (1.0 + t);
  if (multi_rate()) {
    // the FNPF ahead of the SPH step about to be taken (its dt: about the last one)
    while (t_fnpf_ < t + last_sph_dt_ - eps) advance_fnpf(fnpf_dt_);
  }
  double dt;
  {
    ScopedTimer st(t_sph_);
    dt = flume_.step(t_stop);  // 1-5: the open boundaries run in the step's after-step hook
  }
  last_sph_dt_ = dt;
  // 6: every step with one dt; multi-rate: about 8 samples per FNPF step, each weighted
  // by the time since the last (the surface scan per node costs as much as the rest of
  // the exchange, and the FNPF sees only the mean)
  const double now = flume_.time();
  if (!multi_rate() || now - last_feedback_ >= 0.125 * fnpf_dt_ - 1e-12 * (1.0 + now)) {
    ScopedTimer st(t_exchange_);
    feedback_.accumulate(flume_, now - last_feedback_);
    last_feedback_ = now;
  }
  if (!multi_rate()) advance_fnpf(dt);  // 7
  return dt;
}

void TwoWayCoupling::advance_fnpf(double dt) {
  {
    ScopedTimer st(t_exchange_);
    feedback_.deliver(t_fnpf_ + dt);  // the step relaxes toward it at its end
  }
  ScopedTimer st(t_fnpf_watch_);
  for (fnpf::Tank* k : tanks_) k->step(t_fnpf_, dt);
  t_fnpf_ += dt;
  ++fnpf_steps_;
  far_->record(t_fnpf_);  // the kinematics of the new state (its solve starts the next step)
}

}  // namespace hywave::coupling

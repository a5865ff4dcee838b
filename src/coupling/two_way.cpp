#include "coupling/two_way.hpp"

#include <stdexcept>

#include "coupling/sph_open.hpp"

namespace hywave::coupling {

TwoWayCoupling::TwoWayCoupling(sph::Flume& flume, OpenBoundaries& open, std::vector<fnpf::Tank*> tanks,
                               std::shared_ptr<FnpfFarField> far, double fnpf_dt,
                               double feedback_smoothing, FeedbackKind feedback)
    : flume_(flume),
      open_(open),
      tanks_(std::move(tanks)),
      far_(std::move(far)),
      feedback_(feedback_smoothing, feedback),
      fnpf_dt_(fnpf_dt) {
  if (!far_ || tanks_.empty()) throw std::invalid_argument("TwoWayCoupling: no FNPF");
  t_fnpf_ = flume_.time();
  last_feedback_ = t_fnpf_;
  far_->record(t_fnpf_);
}

// Fig. 2, from step 5 (see the header)
double TwoWayCoupling::step(double t_stop) {
  if (multi_rate()) keep_fnpf_ahead();
  const double dt = sph_step(t_stop);   // 5
  open_boundaries(dt);                  // 1-4
  surface_feedback();                   // 6
  if (!multi_rate()) advance_fnpf(dt);  // 7
  return dt;
}

// the FNPF ahead of the SPH step about to be taken (its dt: about the last one)
void TwoWayCoupling::keep_fnpf_ahead() {
  const double t = flume_.time();
  const double eps = 1e-12 * (1.0 + t);
  while (t_fnpf_ < t + last_sph_dt_ - eps) advance_fnpf(fnpf_dt_);
}

double TwoWayCoupling::sph_step(double t_stop) {
  ScopedTimer st(t_sph_);
  last_sph_dt_ = flume_.step(t_stop);
  return last_sph_dt_;
}

void TwoWayCoupling::open_boundaries(double dt) {
  ScopedTimer st(t_sph_);
  open_boundary_step(open_, flume_, dt);
}

// every step with one dt; multi-rate: about 8 samples per FNPF step, each weighted by the
// time since the last (the surface scan per node costs as much as the rest of the
// exchange, and the FNPF sees only the mean)
void TwoWayCoupling::surface_feedback() {
  const double now = flume_.time();
  if (multi_rate() && now - last_feedback_ < 0.125 * fnpf_dt_ - 1e-12 * (1.0 + now)) return;
  ScopedTimer st(t_exchange_);
  feedback_.accumulate(flume_, now - last_feedback_);
  last_feedback_ = now;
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

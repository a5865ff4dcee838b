#pragma once
// Two-way SPH-FNPF coupling: the coupled step of the paper's Fig. 2 (docs/design.md §4).
//
//   1-4  FNPF -> SPH: the open and relaxation particles take eta^F, u^F, w^F from the FNPF
//        far field; kinds, inflow and outflow (coupling/open_boundary.hpp)
//   5    SPH advances one step
//   6    SPH -> FNPF: eta^S and w~^S (P32) at the FNPF coupling-zone nodes
//   7    FNPF advances, its coupling zones blended with the SPH surface (P21)
//
// The loop of steps repeats 1-7; step() starts at 5, so that between two calls (where
// gauges, fields and checkpoints read the state) the SPH's open boundaries already hold
// the far field of the time reached: 5, 1-4 (for the next step), 6, 7.
//
// Two time-stepping modes. One dt (the paper, P13): the FNPF takes each SPH step's dt
// right after it, so the SPH step from t sees the FNPF at t (extrapolated in time to the
// step's mid-point and end from the last two FNPF states). Multi-rate: the FNPF runs at
// its own, larger dt, kept ahead of the SPH; the SPH's boundary data are interpolated in
// time between the two newest FNPF states and the feedback is the mean over the previous
// FNPF step (sampled about 8 times per FNPF step), carried forward to the time the FNPF
// step relaxes toward it (coupling/feedback.hpp).
#include <limits>
#include <memory>
#include <vector>

#include "core/timer.hpp"
#include "coupling/feedback.hpp"
#include "coupling/fnpf_far_field.hpp"
#include "coupling/open_boundary.hpp"
#include "fnpf/tank.hpp"
#include "sph/flume.hpp"

namespace hywave::coupling {

class TwoWayCoupling {
 public:
  // fnpf_dt = 0: one dt for both models; > 0: multi-rate with this FNPF dt. The far field
  // must be the one the flume's open boundaries sample, built over `tanks`.
  // feedback_smoothing: SurfaceFeedback's filter length [m]; feedback: what the FNPF receives.
  TwoWayCoupling(sph::Flume& flume, OpenBoundaries& open, std::vector<fnpf::Tank*> tanks,
                 std::shared_ptr<FnpfFarField> far, double fnpf_dt, double feedback_smoothing,
                 FeedbackKind feedback);
  SurfaceFeedback& feedback() { return feedback_; }

  // One coupled step (Fig. 2); returns the SPH dt. Throws UnstableError from either model.
  double step(double t_stop = std::numeric_limits<double>::infinity());

  double time() const { return flume_.time(); }
  double fnpf_time() const { return t_fnpf_; }
  long fnpf_steps() const { return fnpf_steps_; }
  bool multi_rate() const { return fnpf_dt_ > 0.0; }
  // wall time: the SPH step and its open boundaries, the FNPF steps, and the exchange
  // (feedback sampling and the far field's records)
  const Stopwatch& sph_timer() const { return t_sph_; }
  const Stopwatch& fnpf_timer() const { return t_fnpf_watch_; }
  const Stopwatch& exchange_timer() const { return t_exchange_; }
  // Checkpoint: the far-field records, the feedback, the FNPF's clock and the timers (the
  // flume and the tanks are saved by their owner)
  void serialize(Archive& a) {
    a.section("coupling.two_way");
    a(*far_), a(feedback_), a(t_fnpf_), a(last_sph_dt_), a(last_feedback_), a(fnpf_steps_);
    a(t_sph_), a(t_fnpf_watch_), a(t_exchange_);
  }

 private:
  void keep_fnpf_ahead();         // multi-rate: the far field covers the coming SPH step
  double sph_step(double t_stop);  // step 5
  void open_boundaries(double dt);  // steps 1-4, for the next SPH step
  void surface_feedback();         // step 6
  void advance_fnpf(double dt);    // step 7, with the feedback gathered since the last one

  sph::Flume& flume_;
  OpenBoundaries& open_;
  std::vector<fnpf::Tank*> tanks_;
  std::shared_ptr<FnpfFarField> far_;
  SurfaceFeedback feedback_;
  double fnpf_dt_;
  double t_fnpf_ = 0.0, last_sph_dt_ = 0.0, last_feedback_ = 0.0;
  long fnpf_steps_ = 0;
  Stopwatch t_sph_, t_fnpf_watch_, t_exchange_;
};

}  // namespace hywave::coupling

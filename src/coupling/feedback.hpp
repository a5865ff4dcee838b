#pragma once
// SPH -> FNPF (paper §4.2.4, DESIGN §4 step 6): at the FNPF surface nodes of each coupling
// zone, the SPH free surface eta^S and surface velocity (u~^S, w~^S (P32)), averaged over
// the SPH steps since the last FNPF step (weights dt: the time mean over the FNPF step in
// multi-rate stepping; one SPH step, so the value itself, in one-dt stepping). The tank
// blends them into its coupling zone with (P21) (fnpf/relaxation.hpp).
#include <cstddef>
#include <vector>

#include "fnpf/tank.hpp"
#include "sph/flume.hpp"

namespace hywave::coupling {

// What the FNPF coupling zone receives (case key coupling.feedback, docs/theory.md):
//   eta:     eta^S; the zone relaxes eta toward it, phi_s is free;
//   eta_w:   eta^S, and w~^S blended into the kinematic condition (the paper's P21 with P32);
//   eta_phi: eta^S and a surface potential phi~^S built from the SPH surface velocity,
//            d phi~^S/dx = u~^S + w~^S d eta^S/dx (the tangential derivative of phi at the
//            surface), up to a constant the tank fits to its own phi_s; the zone relaxes
//            both, like a generation zone whose target is the SPH.
enum class FeedbackKind { eta, eta_w, eta_phi };

class SurfaceFeedback {
 public:
  // smoothing: standard deviation [m] of a Gaussian filter applied along each zone's nodes
  // to the means before they are delivered (0: none); renormalised at the zone's ends.
  explicit SurfaceFeedback(double smoothing = 0.0, FeedbackKind kind = FeedbackKind::eta_w)
      : smoothing_(smoothing), kind_(kind) {}
  // Feeds zone `zone` (a coupling zone) of `tank`; samples the flume now, so that a first
  // FNPF step before any SPH step has data.
  void add_zone(fnpf::Tank& tank, std::size_t zone, const sph::Flume& flume);
  // Samples the SPH surface at every node, weighted by the SPH step dt just taken.
  void accumulate(const sph::Flume& flume, double dt);
  // Hands the means to the tanks and starts new means.
  void deliver();
  // Nodes where the SPH was dry at the last sample (they keep their previous value).
  std::size_t dry_nodes() const { return dry_; }
  FeedbackKind kind() const { return kind_; }

  // phi~ at nodes x (increasing) from eta, u, w there: the trapezoidal integral of
  // u + w d eta/dx, zero at the first node (d eta/dx: centred, one-sided at the ends).
  static std::vector<double> surface_potential(const std::vector<double>& x,
                                               const std::vector<double>& eta,
                                               const std::vector<double>& u,
                                               const std::vector<double>& w);

 private:
  struct Zone {
    fnpf::Tank* tank;
    std::size_t zone;
    std::vector<double> x;
    std::vector<double> eta_last, u_last, w_last;  // the last sample (also where dry)
    std::vector<double> eta_sum, u_sum, w_sum;
    double weight = 0.0;
  };
  void sample(Zone& z, const sph::Flume& flume);
  void smooth(const Zone& z, std::vector<double>& v) const;
  double smoothing_;
  FeedbackKind kind_;
  std::vector<Zone> zones_;
  std::size_t dry_ = 0;
};

}  // namespace hywave::coupling

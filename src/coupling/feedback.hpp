#pragma once
// SPH -> FNPF (paper §4.2.4, DESIGN §4 step 6): at the FNPF surface nodes of each coupling
// zone, the SPH free surface eta^S and vertical surface velocity w~^S (P32), averaged over
// the SPH steps since the last FNPF step (weights dt: the time mean over the FNPF step in
// multi-rate stepping; one SPH step, so the value itself, in one-dt stepping). The tank
// blends them into its coupling zone with (P21) (fnpf/relaxation.hpp).
#include <cstddef>
#include <vector>

#include "fnpf/tank.hpp"
#include "sph/flume.hpp"

namespace hywave::coupling {

class SurfaceFeedback {
 public:
  // smoothing: standard deviation [m] of a Gaussian filter applied along each zone's nodes
  // to the means before they are delivered (0: none); renormalised at the zone's ends.
  // with_w: also w~^S (P32), blended into the kinematic condition; false: eta^S only.
  explicit SurfaceFeedback(double smoothing = 0.0, bool with_w = true)
      : smoothing_(smoothing), with_w_(with_w) {}
  // Feeds zone `zone` (a coupling zone) of `tank`; samples the flume now, so that a first
  // FNPF step before any SPH step has data.
  void add_zone(fnpf::Tank& tank, std::size_t zone, const sph::Flume& flume);
  // Samples the SPH surface at every node, weighted by the SPH step dt just taken.
  void accumulate(const sph::Flume& flume, double dt);
  // Hands the means to the tanks and starts new means.
  void deliver();
  // Nodes where the SPH was dry at the last sample (they keep their previous value).
  std::size_t dry_nodes() const { return dry_; }

 private:
  struct Zone {
    fnpf::Tank* tank;
    std::size_t zone;
    std::vector<double> x;
    std::vector<double> eta_last, w_last;  // the last sample (also where dry)
    std::vector<double> eta_sum, w_sum;
    double weight = 0.0;
  };
  void sample(Zone& z, const sph::Flume& flume);
  void smooth(const Zone& z, std::vector<double>& v) const;
  double smoothing_;
  bool with_w_;
  std::vector<Zone> zones_;
  std::size_t dry_ = 0;
};

}  // namespace hywave::coupling

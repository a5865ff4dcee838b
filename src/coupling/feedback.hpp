#pragma once
// SPH -> FNPF (paper §4.2.4, docs/design.md §4 step 6): at the FNPF surface nodes of each coupling
// zone, the SPH free surface eta^S and surface velocity (u~^S, w~^S (P32)), averaged over
// the SPH steps since the last FNPF step (weights dt: the time mean over the FNPF step in
// multi-rate stepping; one SPH step, so the value itself, in one-dt stepping). A mean is
// centred half an FNPF step back, and in multi-rate stepping the FNPF runs ahead, so the
// step it feeds relaxes at a time 1.5 FNPF steps after that centre: the delivered value is
// the mean carried to that time along the line through the last two means (second order
// in the FNPF dt; the lag itself, 3 % of a period at T/100 steps, cost 6-11 % of H in the
// SPH against one-dt stepping). The tank blends them into its coupling zone with (P21)
// (fnpf/relaxation.hpp).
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

// A time mean `mean` centred at t_c, carried to t along the line through the previous
// mean `prev` (centred at t_prev < t_c): second order in the spacing of the means.
inline double carry_to(double t, double mean, double t_c, double prev, double t_prev) {
  return mean + (t - t_c) / (t_c - t_prev) * (mean - prev);
}

// A weighted time mean of a signal: its value, the centre t of its sample times and their
// variance var (sum dt_k (t_k - t)^2 / sum dt_k; D^2/12 for a mean over an interval D).
struct TimeMean {
  double value, t, var;
};
// The three newest means (t0 > t1 > t2) carried to t along the quadratic p whose means
// they are: p = a + b s + c s^2 (s = time - t0) has the mean a + b s_k + c (s_k^2 + var_k)
// over mean k's samples, three equations for (a, b, c). Third order in the spacing (the
// line is second order: 1.5 spacings ahead it is off by about 1.9 (omega D)^2 of the
// amplitude, the quadratic by 2.2 (omega D)^3).
inline double carry_to(double t, const TimeMean& m0, const TimeMean& m1, const TimeMean& m2) {
  const TimeMean* m[3] = {&m0, &m1, &m2};
  double A[3][3], y[3];
  for (int k = 0; k < 3; ++k) {
    const double s = m[k]->t - m0.t;
    A[k][0] = 1.0, A[k][1] = s, A[k][2] = s * s + m[k]->var;
    y[k] = m[k]->value;
  }
  auto det = [](const double (&M)[3][3]) {
    return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
           M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
           M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  };
  const double D = det(A);
  double coef[3];
  for (int c = 0; c < 3; ++c) {  // Cramer's rule
    double B[3][3];
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) B[r][q] = q == c ? y[r] : A[r][q];
    coef[c] = det(B) / D;
  }
  const double s = t - m0.t;
  return coef[0] + coef[1] * s + coef[2] * s * s;
}

class SurfaceFeedback {
 public:
  // smoothing: standard deviation [m] of a Gaussian filter applied along each zone's nodes
  // to the means before they are delivered (0: none); renormalised at the zone's ends.
  explicit SurfaceFeedback(double smoothing = 0.0, FeedbackKind kind = FeedbackKind::eta_w)
      : smoothing_(smoothing), kind_(kind) {}
  // Feeds zone `zone` (a coupling zone) of `tank`; samples the flume now, so that a first
  // FNPF step before any SPH step has data.
  void add_zone(fnpf::Tank& tank, std::size_t zone, const sph::Flume& flume);
  // Samples the SPH surface at every node (at the flume's time), weighted by the SPH
  // step dt just taken.
  void accumulate(const sph::Flume& flume, double dt);
  // Hands the tanks the means, carried to time t_relax (when the FNPF step they feed
  // relaxes toward them), and starts new means.
  void deliver(double t_relax);
  // Nodes where the SPH was dry at the last sample (they keep their previous value).
  std::size_t dry_nodes() const { return dry_; }
  FeedbackKind kind() const { return kind_; }
  // Checkpoint: each zone's last sample, running sums and delivered means
  void serialize(Archive& a);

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
    double weight = 0.0, t_sum = 0.0, t2_sum = 0.0;  // sums of dt, dt t and dt t^2
    // the last two deliveries' means, newest first (for the carry to t_relax)
    struct Means {
      std::vector<double> eta, u, w;
      double t, var;
    };
    std::vector<Means> history;
  };
  void sample(Zone& z, const sph::Flume& flume);
  void smooth(const Zone& z, std::vector<double>& v) const;
  double smoothing_;
  FeedbackKind kind_;
  std::vector<Zone> zones_;
  std::size_t dry_ = 0;
  std::vector<double> eta_, u_, w_;  // a zone's sampled surface (scratch)
  std::vector<std::uint8_t> ok_;
};

}  // namespace hywave::coupling

#pragma once
// Relaxation zones (Larsen & Dancy 1983) with the paper's weight (P20):
//   gamma(chi) = 1 - (exp(chi^beta) - 1)/(e - 1),  chi in [0, 1] across the zone,
// chi = 0 (gamma = 1, pure computed solution) on the side facing the computed interior and
// chi = 1 (gamma = 0, pure target) at the outer end. After each step
//   eta <- gamma eta + (1 - gamma) eta_target, and the same for phi_s.
#include <functional>
#include <string>
#include <vector>

namespace hywave::fnpf {

// Target state at a surface node: eta and phi_s of the wave to relax toward.
using SurfaceTarget = std::function<void(double x, double t, double& eta, double& phi_s)>;

// generate: toward the incident wave; absorb: toward still water; coupling: toward the
// SPH surface (see below)
enum class ZoneKind { generate, absorb, coupling };
const char* to_string(ZoneKind k);

struct RelaxationZone {
  double x_min = 0.0, x_max = 0.0;
  ZoneKind kind = ZoneKind::absorb;
  double beta = 3.5;
  bool interior_at_max;    // true: the computed interior lies beyond x_max
  // Time scale of the blend. tau > 0: relaxation at the rate (1 - gamma)/tau, so each step
  // blends with the weight exp(-(1 - gamma) dt / tau) and the zone's strength does not
  // depend on dt. tau <= 0: gamma itself once per step (the classic Larsen-Dancy form,
  // which grows stronger, and more reflective, as dt shrinks).
  double tau = 0.0;
  SurfaceTarget target;    // empty: still water (absorb)
  // Optional weight gamma(x) replacing the chi-based one (coupling zones use 1 - alpha_r of
  // the SPH relaxation zone, so that both sides of the exchange blend alike, docs/design.md §4).
  std::function<double(double)> weight;
  // Coupling zones (ZoneKind::coupling, paper §4.2.4): the SPH surface eta^S, vertical
  // surface velocity w~^S (P32) and surface potential phi~^S (up to a constant) at the
  // zone's nodes, set by the coupler before each step. eta is relaxed toward eta^S after
  // the step; w~ (if given) is blended with w~^S in the kinematic condition (P6) with
  // gamma (P21); phi_s (if phi~^S is given) is relaxed toward phi~^S + c, c the
  // gamma-weighted mean of phi_s - phi~^S over the zone (the SPH knows phi only up to a
  // constant, the FNPF fixes it where it dominates); otherwise phi_s follows through (P7).
  std::vector<double> eta_feedback, w_feedback, phi_feedback;
  bool has_feedback = false;
  // filled by the tank: node indices inside the zone and their weights gamma
  std::vector<int> nodes;
  std::vector<double> gamma;
};

double relaxation_weight(double chi, double beta);

}  // namespace hywave::fnpf

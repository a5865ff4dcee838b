#pragma once
// Damping zone (sponge) for SPH-only flumes: after each step the velocity of fluid
// particles in [x_min, x_max] decays as u <- u exp(-mu(x) dt), with the smooth ramp
// mu(x) = strength * chi^2, chi = (x - x_start)/(x_end - x_start) in [0, 1], chi = 0 on
// the side facing the tank's interior (the nearer end of the tank is the zone's end).
#include "sph/particles.hpp"

namespace hywave::sph {

struct DampingZone {
  double x_min = 0.0, x_max = 0.0;
  bool interior_at_max = false;  // true when the zone sits at the left end of the tank
  double strength = 10.0;        // mu at the outer end [1/s]
  void apply(Particles& P, double dt) const;
};

}  // namespace hywave::sph

#pragma once
// The weakly compressible water of the SPH: the equation of state (P5), p = c0^2 (rho - rho0),
// and what follows from it. Every model that turns a density into a pressure or back (the
// solver, the walls' and the structures' ghosts, the open boundaries, the start lattice)
// does it here.
#include <cmath>

namespace hywave::sph {

struct Fluid {
  double rho0 = 1000.0;  // reference density [kg/m^3]
  double c0 = 20.0;      // numerical sound speed [m/s]
  double g = 9.81;       // gravity [m/s^2]

  double pressure(double rho) const { return c0 * c0 * (rho - rho0); }  // (P5)
  double density(double p) const { return rho0 + p / (c0 * c0); }       // (P5) inverted
  // The exact hydrostatic density `depth` below the surface: dp/dz = -rho g with (P5) and
  // p = 0 at the surface give rho = rho0 exp(g depth / c0^2).
  double hydrostatic_density(double depth) const { return rho0 * std::exp(g * depth / (c0 * c0)); }
};

}  // namespace hywave::sph

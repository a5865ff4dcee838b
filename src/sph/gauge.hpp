#pragma once
// Surface elevation and point values from the particles.
//  eta(x): the highest z at which the kernel-summed fluid fraction sum_j W V_j (fluid
//  particles) is >= 1/2, found by scanning down from above the highest particle near x in
//  steps of dx/4 and interpolating linearly between the last two samples.
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace hywave::sph {

// Kernel-summed fluid fraction at (x, z).
double fluid_fraction(const Particles& P, const CellList& cells, const Kernel& K, double x, double z);
// Surface elevation at x; NaN where no fluid particle is within the kernel support of x.
double surface_elevation(const Particles& P, const CellList& cells, const Kernel& K, double x,
                         double dx, double z_bottom);
// Shepard-interpolated pressure and velocity at (x, z) over fluid particles; false if the
// point has no fluid neighbours (dry).
bool sample_point(const Particles& P, const CellList& cells, const Kernel& K, double x, double z,
                  double& p, double& u, double& w);
// The SPH surface data the FNPF receives at a surface node x (paper §4.2.4): eta^S =
// surface_elevation(x) and the surface velocity, vertical (P32) and horizontal alike,
//   w~^S = sum_j w_j W(x_s - x_j) V_j / sum_j W(x_s - x_j) V_j   at x_s = (x, eta^S),
// j over the integrated (fluid and relaxation) particles; false where dry.
bool surface_feedback(const Particles& P, const CellList& cells, const Kernel& K, double x,
                      double dx, double z_bottom, double& eta, double& u, double& w);

}  // namespace hywave::sph

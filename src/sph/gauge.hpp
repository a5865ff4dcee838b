#pragma once
// Surface elevation and point values from the particles.
//  eta(x): the highest z at which the kernel-summed fluid fraction sum_j W V_j (fluid
//  particles) is >= 1/2, found by scanning down from above the highest particle near x in
//  steps of dx/4 and interpolating linearly between the last two samples.
#include <string>

#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace hywave::sph {

// How the SPH's free surface is read (case key sph.surface_reading; docs/theory.md):
//   fraction: surface_elevation below (the level of fluid fraction 1/2);
//   volume:   column_surface below (the water's volume over the column).
enum class SurfaceReading { fraction, volume };

// Kernel-summed fluid fraction at (x, z).
double fluid_fraction(const Particles& P, const CellList& cells, const Kernel& K, double x, double z);
// Surface elevation at x; NaN where no fluid particle is within the kernel support of x.
double surface_elevation(const Particles& P, const CellList& cells, const Kernel& K, double x,
                         double dx, double z_bottom);
// The column-volume surface at x: the bed plus the water's volume per unit length there,
//   eta_V(x) = z_bed + sum_j V_j G(x_j - x),   V_j = m_j / rho_j over all water,
// G(s) = exp(-s^2/h^2) / (sqrt(pi) h erf(3.5)) on |s| < 3.5 h (a Gaussian normalised on its
// support), with each particle's mirror images about x_left and x_right (the water's
// horizontal extent: walls, or the outer edge of an open zone's water) so that G's part
// beyond an end folds back. Its integral over [x_left, x_right] is the water's volume, so a
// far field relaxed toward it receives the SPH's mass, not a level that moves as the
// lattice near the surface relaxes. Unlike the fraction level it needs the bed z_bed(x)
// and counts spray over the column; on a lattice of columns dx apart it is exact to
// 1.3e-6 relative for h >= dx (the sum of the sampled Gaussian). NaN where no water is
// within reach.
double column_surface(const Particles& P, const CellList& cells, double x, double h,
                      double z_bed, double x_left, double x_right);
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
// The velocity part of it at (x, eta) for a surface eta read either way.
bool surface_velocity(const Particles& P, const CellList& cells, const Kernel& K, double x,
                      double eta, double& u, double& w);

}  // namespace hywave::sph

#pragma once
// Free-surface detection (Marrone et al. 2010, J. Comput. Phys. 229:3652):
//  1. lambda_i, the smallest eigenvalue of A_i = sum_j (r_j - r_i) (x) grad_i W_ij V_j
//     (the inverse of the renormalisation matrix): lambda <= 0.2 -> free surface,
//     lambda >= 0.75 -> interior;
//  2. between the two, the "umbrella" scan: with n the normal -B_i sum_j grad_i W_ij V_j
//     (normalised) and T = r_i + h n, particle i is on the free surface unless a neighbour
//     j lies in the umbrella: |r_ji| >= sqrt(2) h and |r_j - T| < h, or |r_ji| < sqrt(2) h
//     and |n . (r_j - T)| + |tau . (r_j - T)| < h.
// Sets Particles::free_surface (0/1) for fluid particles; others get 0.
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace hywave::sph {

struct FreeSurfaceStats {
  std::size_t surface = 0;  // particles flagged
};

FreeSurfaceStats detect_free_surface(Particles& P, const CellList& cells, const Kernel& K);

}  // namespace hywave::sph

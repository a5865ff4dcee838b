#pragma once
// The energy budget of the delta-SPH right-hand side (rhs.hpp): the power each term puts
// into the water, and its work summed over the steps. With the water's energy
// E = sum m |u|^2/2 + sum m g z + sum m e(rho), e' = p/rho^2 (Flume::energy), the
// right-hand side gives
//   dE/dt = sum_i m_i u_i . (a_p + a_v)_i + sum_i m_i (p_i/rho_i^2) (rhodot_c + rhodot_d)_i
// (gravity's work is the fall of sum m g z). Per term, over the integrated particles i:
//   viscous    sum m_i u_i . a_v,i                       (the artificial viscosity, P4)
//   delta      sum m_i p_i/rho_i^2 rhodot_d,i            (the density diffusion, P3)
//   pressure   sum m_i [u_i . a_p,i + p_i/rho_i^2 rhodot_c,i]
// each split by the pair's other particle j: water (fluid, relaxation, halo) or a wall
// (ghosts of the walls, the bed and the structures, open particles). Over water pairs the
// pressure term is antisymmetric and sums to zero (it only carries energy from particle
// to particle, and across the edges of a window); with walls it is the walls' work.
// The viscous term over water pairs is never positive (V_i V_j F (u_ji . r_ji)^2 / r^2).
// What the terms do not account for, E(t) - E(0) - sum of the works, is the time
// integration's (and the frozen configuration's, the damping zones', the air load's).
#include <array>

#include "core/archive.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/rhs.hpp"

namespace hywave::sph {

struct TermPowers {  // [W per m of width]
  double viscous = 0, viscous_walls = 0;
  double delta = 0, delta_walls = 0;
  double pressure = 0, pressure_walls = 0;
  static constexpr int size = 6;
  std::array<double, size> values() const {
    return {viscous, viscous_walls, delta, delta_walls, pressure, pressure_walls};
  }
  static TermPowers from(const std::array<double, size>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5]};
  }
};

// The powers at the particles' state now (the ghosts' values as last set), over the
// integrated particles with x in [x_min, x_max]. cells: holds every particle and is valid
// for queries within the kernel support (Solver::cells between steps). The reference
// sums (rhs_reference.cpp), the renormalised density gradient recomputed here.
TermPowers term_powers(const Particles& P, const Kernel& K, const RhsParams& prm, const CellList& cells,
                       double x_min, double x_max);

// The work of each term since the start: the trapezoid rule over the steps.
class DissipationBudget {
 public:
  DissipationBudget(double x_min, double x_max) : x_min_(x_min), x_max_(x_max) {}
  double x_min() const { return x_min_; }
  double x_max() const { return x_max_; }
  void add(const TermPowers& now, double dt);
  const TermPowers& work() const { return work_; }
  const TermPowers& power() const { return last_; }
  void serialize(Archive& a);

 private:
  double x_min_, x_max_;
  TermPowers work_, last_;
  bool started_ = false;
};

}  // namespace hywave::sph

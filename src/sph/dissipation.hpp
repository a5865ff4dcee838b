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
//   air        sum m_i u_i . a_air,i   (a chamber's air on the water's surface layer)
// each split by the pair's other particle j: water (fluid, relaxation, halo), a wall
// (the ghosts of the end walls and the bed, open particles) or a structure (its ghosts). Over water pairs the
// pressure term is antisymmetric and sums to zero (it only carries energy from particle
// to particle, and across the edges of a window); with walls it is the walls' work.
// The viscous term over water pairs is never positive (V_i V_j F (u_ji . r_ji)^2 / r^2).
// What the terms do not account for, E(t) - E(0) - sum of the works, is the time
// integration's (and the frozen configuration's, the damping zones', the wave maker's
// stroke through the particles it moves).
#include <array>
#include <cstdint>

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
  double air = 0;
  double viscous_structures = 0, delta_structures = 0, pressure_structures = 0;
  static constexpr int size = 10;
  std::array<double, size> values() const {
    return {viscous, viscous_walls, delta, delta_walls, pressure, pressure_walls, air,
            viscous_structures, delta_structures, pressure_structures};
  }
  static TermPowers from(const std::array<double, size>& v) {
    return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], v[9]};
  }
};

// The powers at the particles' state now (the ghosts' values as last set), over the
// integrated particles with x in [x_min, x_max]. cells: holds every particle and is valid
// for queries within the kernel support (Solver::cells between steps). The reference
// sums (rhs_reference.cpp), the renormalised density gradient recomputed here. a_air_x,
// a_air_z (or nullptr): the air's load per particle (Chambers::assign). region (or
// nullptr): the pairs' regions (rhs.hpp, regions_meet), as the right-hand side keeps them.
TermPowers term_powers(const Particles& P, const Kernel& K, const RhsParams& prm, const CellList& cells,
                       double x_min, double x_max, const double* a_air_x = nullptr,
                       const double* a_air_z = nullptr, const std::uint16_t* region = nullptr);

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

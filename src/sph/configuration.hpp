#pragma once
// The frozen configuration of the dual-criteria scheme (Zhang, Rezavand & Hu 2020,
// J. Comput. Phys. 404:109135; docs/theory.md, "Dual-criteria time stepping").
// Formed once per advection step from the neighbour list at the positions r^n:
//   the pairs within the kernel support (one scan of the cell list), and per pair
//     F(r_ij)  (<= 0),  r_ji = r_j - r_i,  F(r_ij) / |r_ji|^2,
//   per particle the renormalisation L_i (B_i^-1, or I where lambda_i < lambda_min),
//   lambda_i, V_i = m_i/rho_i and 1/rho_i for the momentum equation: the pair factor
//   V_i F_ij V_j (r_ji as float, the same value with the sign changed for the pair's other
//   order) is then exactly antisymmetric in i, j, and momentum is exact to the double
//   round-off of the sums over the sub-steps.
// Every acoustic sub-step of that advection step evaluates the delta-SPH right-hand side
// of rhs.hpp with this geometry in two pair passes that read only the cache: momentum()
// (pressure, viscosity and the density gradient <grad rho>^L, from rho^{k+1/2}) and, once
// the velocities are kicked, continuity() (with the delta-term, from u^{k+1}). At the moment of forming,
// evaluate() gives FastRhs's derivatives to the cache's float rounding (tests).
// The pair data are float, the sums accumulate in double (docs/performance.md: what float
// costs); positions stay double.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"
#include "sph/rhs.hpp"

namespace hywave::sph {

// An allocator that leaves new elements uninitialised (resize() without the zero fill; the
// pair buffers are written right after they grow).
template <class T>
struct NoInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = NoInitAllocator<U>;
  };
  NoInitAllocator() = default;
  template <class U>
  NoInitAllocator(const NoInitAllocator<U>&) {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};
template <class T>
using PairVector = std::vector<T, NoInitAllocator<T>>;

class Configuration {
 public:
  using real = float;
  // cells: built on P's current positions, cells at least the kernel support wide.
  // region (or nullptr): as FastRhs::build's.
  void form(const Particles& P, const Kernel& K, const RhsParams& prm, const CellList& cells,
            const std::uint16_t* region = nullptr);
  // The right-hand side at the current rho, p, u, w with the geometry of form(): momentum()
  // then continuity(). Fills every entry of D.
  void evaluate(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  // <grad rho>^L and lambda for every particle, du/dt and dw/dt for the integrated ones (0
  // for the others): reads rho, p, u, w.
  void momentum(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  // drho/dt for the integrated particles (0 for the others): reads rho, u, w and the
  // <grad rho>^L that momentum() left in D.
  void continuity(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  // The same two passes called by every thread of an enclosing parallel region, which
  // share the loop (one region for a whole sub-step; Solver::step_dual). D must be sized
  // and the configuration formed for P: not checked here.
  void momentum_shared(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  void continuity_shared(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  std::size_t size() const { return off_.empty() ? 0 : off_.size() - 1; }
  std::size_t pairs() const { return j_.size(); }
  double mean_neighbours() const { return size() ? double(pairs()) / double(size()) : 0.0; }

 private:
  template <Viscosity V>
  void momentum_t(const Particles& P, const RhsParams& prm, Derivatives& D) const;
  template <KernelType T, bool REGIONS>
  void form_t(const Particles& P, const Kernel& K, const RhsParams& prm, const CellList& cells,
              const std::uint16_t* region);
  struct Buffer {  // one thread's pairs during form()
    PairVector<std::uint32_t> j;
    PairVector<real> fv, rx, rz, fvr2;
    void clear() { j.clear(), fv.clear(), rx.clear(), rz.clear(), fvr2.clear(); }
  };
  // form_t's stages (configuration.cpp), inlined into its hot loop over the particles:
  // particle i's pairs within the support, selected from its cells' candidates,
  template <bool REGIONS>
  [[gnu::always_inline]] inline std::size_t select_pairs(const CellList& cells,
                                                         const std::uint16_t* region, double r2_max,
                                                         std::size_t i, double xi, double zi,
                                                         std::size_t before, Buffer& b) const;
  // their kernel factors and the renormalisation sums,
  template <KernelType T>
  [[gnu::always_inline]] inline void pair_factors(const Particles& P, const Kernel& K, double xi,
                                                  double zi, std::size_t before, std::size_t m,
                                                  Buffer& b, double& bxx, double& bxz,
                                                  double& bzz) const;
  // and the whole particle: its pairs, then its per-particle values and L_i
  template <KernelType T, bool REGIONS>
  [[gnu::always_inline]] inline void form_particle(const Particles& P, const Kernel& K,
                                                   const RhsParams& prm, const CellList& cells,
                                                   const std::uint16_t* region, double r2_max,
                                                   std::size_t i, Buffer& b);
  void resize_per_particle(std::size_t n);  // the per-particle arrays and the threads' buffers
  std::vector<Buffer> local_;
  std::vector<std::size_t> off_;          // CSR offsets (n + 1)
  PairVector<std::uint32_t> j_;          // neighbours within the support
  PairVector<real> fv_, rx_, rz_, fvr2_;  // per pair: F, r_ji, F / r^2
  std::vector<double> xs_, zs_;           // positions in the cell list's order (the scan)
  std::vector<double> lxx_, lxz_, lzz_, lambda_;  // per particle
  std::vector<double> inv_rho_, vol_;              // 1 / rho_i, V_i at the forming
};

}  // namespace hywave::sph

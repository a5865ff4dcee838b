#pragma once
// The open relaxation boundary of an SPH domain (paper §4.2, docs/design.md §4 steps 1-4): at an
// open end the SPH domain takes eta, u and w from a FarField through
//
//   outer boundary | open zone (w_open) | relaxation zone (L_r) | fluid zone ...
//        x_outer       open particles      relaxation particles     fluid particles
//                   x_open = L_a (left end)            x_fluid = L_b (left end)
//
// (mirrored at a right end). w_open covers the kernel support in whole particle layers.
// After every SPH step, in the order of the paper's Fig. 2:
//   1. kinds by position (§4.2.1): open -> relaxation -> fluid and back; particles that
//      left through the outer boundary are removed (with the segment inflow their mass
//      given to the two nearest segments, P16-P19);
//   2. relaxation particles (§4.2.2): u_x <- alpha_r u_x + (1 - alpha_r) u_x^F (P20-P21),
//      w too with relax_w;
//      free-surface particles removed / added where they stand more than dx above / below
//      the blended surface alpha_r eta^S + (1 - alpha_r) eta^F (Fig. 4);
//   3. open particles (§4.2.3): u_x = u_x^F; w and p from a quadratic MLS reconstruction
//      (P22-P30) over the relaxation particles at interpolation nodes on x = x_open, carried
//      to each open particle with the reconstructed gradient (P31); rho from p;
//   4. inflow through the outer boundary: by rows (default), a particle one dx behind each
//      open particle that is a full dx in, where that place is free and the far field
//      flows in; or by the paper's mass flux (P14-P15): segments of height dx up to the
//      far-field surface accumulate rho_s dz_s (u^F . n) dt, a particle is injected at a
//      segment's centre when its mass exceeds a reference particle's, the nearest open
//      particle removed when it falls below minus one (mass_flux.cpp).
// Open particles are not integrated by the solver: they move with the far field's velocity
// (docs/theory.md: the choice for their vertical motion).
// All queries of a step are made before any particle is added or removed (the solver's
// cell list indexes the particles as they were): OpenBoundaries::apply collects the
// changes of every end and applies them at the end.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "core/communicator.hpp"
#include "core/timer.hpp"
#include "coupling/far_field.hpp"
#include "coupling/return_current.hpp"
#include "sph/cell_list.hpp"
#include "sph/fluid.hpp"
#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace hywave::coupling {

// Where the zones of one open end lie. side = +1: the end is at the left (x_outer <
// x_open < x_fluid, inflow is +x); side = -1: at the right.
struct OpenEndGeometry {
  int side = +1;
  double x_outer = 0.0, x_open = 0.0, x_fluid = 0.0;
  double beta = 3.5;  // (P20)
  // inward distance from the outer boundary
  double xi(double x) const { return side * (x - x_outer); }
  double open_width() const { return side * (x_open - x_outer); }
  double relaxation_length() const { return side * (x_fluid - x_open); }
  enum class Where { outside, open, relaxation, fluid };
  Where where(double x) const;
  // (P20): 1 at x_fluid (pure SPH), 0 at x_open (pure far field); 0 in the open zone,
  // 1 in the fluid zone.
  double alpha(double x) const;
};

struct OpenBoundarySettings {
  double dx = 0.01;
  sph::Fluid fluid;  // rho0, c0, g
  double z_top = 1.0;  // highest segment centre considered (the top of the SPH domain)
  // terms of the interface nodes' fit (coupling.open_fit): 6 quadratic MLS (P23), 3
  // linear, 1 the Shepard average with the hydrostatic carry
  int fit_terms = 6;
  // how particles enter through the outer boundary (coupling.open_inflow): by the segments'
  // mass budget (P14-P15, the paper) or row by row, one dx behind each row's outermost
  // open particle (mass_flux.cpp)
  enum class Inflow { segments, rows };
  Inflow inflow = Inflow::rows;
  bool relax_w = false;  // (P21) on w as well as u_x (coupling.relax_w)
  // the free surface brought to the blended level by adding and removing surface
  // particles (Fig. 4; coupling.surface_particles)
  bool surface_particles = true;
  // > 0: (P21)'s weight alpha_r belongs to a step of this length [s], and a step of dt
  // blends with alpha_r^(dt / blend_dt), the same relaxation per unit time (the dual
  // scheme's advection step is several acoustic steps long; blend_dt is the paper
  // scheme's step time.cfl h / c0). 0: alpha_r per step, the paper's.
  double blend_dt = 0.0;
};

// What an open boundary did (summary.json: sph.open_boundary).
struct OpenBoundaryLedger {
  double mass_in = 0.0, mass_out = 0.0;  // by injection/addition, by removal [kg/m]
  std::int64_t injected = 0;             // by the inflow (rows, or segments: P14-P15)
  std::int64_t removed_segment = 0;      // nearest open particle of a segment below -m_ref
  std::int64_t removed_outside = 0;      // left through the outer boundary
  std::int64_t surface_added = 0, surface_removed = 0;  // relaxation zone (Fig. 4)
  double surface_mass_in = 0.0, surface_mass_out = 0.0;  // their mass, part of mass_in/out
  std::int64_t mls_fallbacks = 0;        // nodes where the chosen MLS fit was refused
};

// One open end. Made by OpenBoundaries; its phases are called by OpenBoundaries::apply.
class OpenEnd {
 public:
  OpenEnd(OpenEndGeometry geo, const OpenBoundarySettings& s, std::function<double(double)> bed,
          const FarField& far);
  const OpenEndGeometry& geometry() const { return geo_; }
  // Over the SPH's strips: the relaxation zone's columns are read over all ranks (relax).
  void set_ranks(const Communicator* comm) { comm_ = comm; }

  // Changes collected over all ends before they are applied.
  struct Changes {
    std::vector<std::size_t> remove;  // particle indices (unique)
    std::vector<std::uint8_t> marked; // per particle: already in `remove`
    struct New {
      double x, z, u, w, rho, m;
      sph::Kind kind;
      int group = 0;  // its phase and end (OpenBoundaries::apply: the order of the ids)
    };
    std::vector<New> add;
    // empty, for n particles (the buffers keep their capacity between steps)
    void reset(std::size_t n) {
      remove.clear();
      marked.assign(n, 0);
      add.clear();
    }
    void mark(std::size_t i) {
      if (!marked[i]) {
        marked[i] = 1;
        remove.push_back(i);
      }
    }
  };

  // an interface node's reconstruction (set_open, P22-P30)
  struct NodeFit {
    bool ok = false;
    double p = 0.0, dpdx = 0.0, dpdz = 0.0;
    double w = 0.0, dwdx = 0.0, dwdz = 0.0;
  };

  // 0. open particles move with the far-field velocity over the step [t - dt, t]
  //    (they are not integrated by the solver)
  void advect_open(sph::Particles& P, double t, double dt) const;
  // 1. kinds by position; particles outside are marked for removal, their mass to segments
  void classify(sph::Particles& P, Changes& ch, OpenBoundaryLedger& L);
  // 2. relaxation particles: (P21) on u_x, free-surface particles to the blended surface
  void relax(sph::Particles& P, double t, double dt, Changes& ch, OpenBoundaryLedger& L) const;
  // 3. open particles: u_x from the far field, w and p by MLS at the interface nodes
  void set_open(sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K, double t,
                OpenBoundaryLedger& L) const;
  // 4. the inflow through the outer boundary over dt: the segments' mass flux, injections
  //    and removals (P14-P15), or the rows' (s_.inflow)
  void mass_flux(const sph::Particles& P, double t, double dt, Changes& ch, OpenBoundaryLedger& L);

  // Segment bookkeeping (tests): accumulated mass per segment, bottom up.
  const std::vector<double>& segment_mass() const { return m_s_; }
  void serialize(Archive& a) { a(m_s_); }  // checkpoint: the segments' masses (P15)

 private:
  // which particles belong to this end: every non-ghost particle within the open and
  // relaxation zones, or outside
  bool claims(double x) const { return geo_.where(x) != OpenEndGeometry::Where::fluid; }
  // the mass of a removed particle at height z goes to the two nearest segments (P16-P19)
  void give_to_segments(double z, double m);
  // set_open's stages: the MLS reconstruction at the interface nodes into fit_, then the
  // open particles' values from it
  void fit_interface_nodes(const sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K,
                           double t, OpenBoundaryLedger& L) const;
  void carry_to_open_particles(sph::Particles& P, double t) const;
  // the two inflows of mass_flux()
  void segment_inflow(const sph::Particles& P, double t, double dt, Changes& ch, OpenBoundaryLedger& L);
  void row_inflow(const sph::Particles& P, double t, Changes& ch, OpenBoundaryLedger& L) const;
  // hydrostatic SPH density at depth below the surface eta (as the initial lattice)
  double rho_at(double z, double eta) const;
  // geo_.alpha(x) from a table (the hot loop of relax())
  double alpha(double x) const;
  // the weight of a step: alpha(x)^e, e = dt / blend_dt (1 when blend_dt is 0)
  double alpha(double x, double e) const { return e == 1.0 ? alpha(x) : std::pow(alpha(x), e); }
  static constexpr int kAlphaTable = 16384;
  std::vector<double> alpha_table_;

  OpenEndGeometry geo_;
  OpenBoundarySettings s_;
  std::function<double(double)> bed_;
  const FarField& far_;
  double z_bed_outer_, z_bed_open_;
  std::vector<double> m_s_;  // segment masses (P15), bottom up
  // scratch of one update, kept between steps so that the steady state allocates nothing
  mutable std::vector<NodeFit> fit_;                         // set_open: per node
  mutable std::vector<std::array<double, 5>> fit_neighbours_;  // set_open: one node's
  mutable std::vector<std::size_t> near_, top_;              // row_inflow, relax
  // relax: each column's top particle over all ranks (its state, id, and its index here or
  // none: another rank's)
  struct Top {
    bool any = false;
    double x = 0, z = 0, u = 0, w = 0, rho = 0, m = 0;
    std::int64_t id = 0;
    std::size_t local = 0;
  };
  mutable std::vector<Top> tops_;
  mutable std::vector<double> column_buf_;
  const Communicator* comm_ = nullptr;
  void column_tops(const sph::Particles& P) const;
};

// All open ends of one SPH domain.
class OpenBoundaries {
 public:
  OpenBoundaries(const OpenBoundarySettings& s, std::function<double(double)> bed,
                 std::shared_ptr<const FarField> far);
  // The return current (coupling/return_current.hpp) with the window W [s]: call before
  // add_end; the ends then see the far field with it.
  void enable_return_current(double window);
  void add_end(const OpenEndGeometry& geo);
  const ReturnCurrent* return_current() const { return return_current_.get(); }
  bool empty() const { return ends_.empty(); }
  const std::vector<std::unique_ptr<OpenEnd>>& ends() const { return ends_; }
  // Kinds of a freshly built particle set (all fluid) set by position: call once at start.
  void classify_initial(sph::Particles& P);
  // The whole boundary update after an SPH step that ended at time t (steps 0-4 above).
  void apply(sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K, double t,
             double dt);
  // Over the SPH's strips (sph/decomposition.hpp): the ledger and the inflows below are the
  // ranks' sums, and collective.
  void set_ranks(const Communicator* comm) {
    comm_ = comm;
    for (auto& e : ends_) e->set_ranks(comm);
  }
  OpenBoundaryLedger ledger() const;
  double net_inflow() const {
    const OpenBoundaryLedger L = ledger();
    return L.mass_in - L.mass_out;
  }
  // The net mass in [kg/m] through each end (in add_end order): particles added minus
  // particles removed, each counted at the end nearer to it.
  std::vector<double> net_inflow_per_end() const;
  // The far field's volume inflow [m^2/s] through each end's outer boundary at time t,
  // without the return current (end_inflow: below and above the still level).
  std::vector<EndInflow> far_inflow_per_end(double t) const;
  // A fresh ledger: the mass ledger of a run starts at t = 0, after the SPH's settling.
  void reset_ledger() {
    ledger_ = {};
    end_net_.assign(end_net_.size(), 0.0);
  }
  const FarField& far_field() const { return *far_; }  // without the return current
  const Stopwatch& timer() const { return timer_; }  // wall time in apply()
  // Checkpoint: the ledger, the segments and the return current's means
  void serialize(Archive& a);

 private:
  Stopwatch timer_;
  OpenBoundarySettings s_;
  std::function<double(double)> bed_;
  std::shared_ptr<const FarField> far_;   // the far field as given
  std::unique_ptr<ReturnCurrent> return_current_;
  std::shared_ptr<const FarField> seen_;  // as the ends see it (far_, or with the current)
  std::vector<std::unique_ptr<OpenEnd>> ends_;
  OpenBoundaryLedger ledger_;
  OpenEnd::Changes changes_;  // one step's, reused
  std::vector<double> end_net_;  // net mass in per end [kg/m]
  const Communicator* comm_ = nullptr;  // the strips' ranks, or none
  std::vector<double> group_count_, group_count_all_;  // apply: the new particles' ids
  std::vector<std::int64_t> group_next_;
  std::size_t end_of(double x) const;  // the end whose outer boundary is nearest x
};

}  // namespace hywave::coupling

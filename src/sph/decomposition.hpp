#pragma once
// The SPH over several MPI ranks: strips along x, one per rank (paper §4.4; Guo et al. 2018,
// its ref. [67]). Rank r owns the water with cuts[r] <= x < cuts[r+1]; it also holds
//   - halo copies (Kind::halo) of the other strips' water within `halo` of its strip, their
//     state refreshed from their owners before every right-hand side (refresh(), a
//     before_rhs hook: non-blocking sends and receives of x, z, u, w, rho, p);
//   - the wall ghosts within `halo` of its strip, each interpolated here from the water
//     around its node (GhostBoundary::update), as on one rank. When the cuts move, a rank
//     takes the ghosts it now needs from their owners (the strip holding them), with their
//     state, and drops those it no longer needs.
// The halo is as wide as the longest chain of dependencies of an owned particle's
// right-hand side: its neighbours (one support), their renormalised density gradient (a
// second), and the ghosts among those, each interpolated from the water within a support
// of its node (a third), plus how far a bed ghost's node lies across x from it (a sloping
// bed) and the lists' skin (the particles' motion over the step). Within it every value an
// owned particle reads is the one rank would compute. A vertical wall's, a structure's
// ghosts have their nodes up to two supports across x: the cuts keep five supports and the
// skin away from the end walls, the structures, the chambers and the open ends
// (DecompositionConfig::keep_out; Flume::distribute).
// Between steps (exchange()) the water that left its strip moves to its new owner with its
// derivatives, and the halos are formed afresh; the global dt is one reduction per step
// (Solver::reduce_max).
// Load balancing (balance()): every balance_every steps the ranks' measured work (the wall
// time between exchanges less the time spent waiting for messages) per owned particle weights a
// histogram of the particles along x; each cut moves a fraction balance_relaxation of the
// way to where the weighted counts split evenly, so that a rank whose particles cost more
// (breaking, dense neighbourhoods, the walls' ghosts) gets a narrower strip. A cut moves at
// most half a halo per balancing, so that every ghost's new owner already holds it.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/archive.hpp"
#include "core/communicator.hpp"
#include "sph/particles.hpp"

namespace hywave::sph {

class Solver;

struct DecompositionConfig {
  double x_min = 0.0, x_max = 1.0;  // the SPH domain: the cuts lie inside it
  double halo = 0.1;                // halo width [m] (three supports, the skin, the bed's node offset)
  int balance_every = 20;           // advection steps between load balancing; 0: fixed cuts
  double balance_relaxation = 0.5;  // fraction of the way to the balanced cut per balancing
  double bin = 0.01;                // the balancing histogram's bin [m] (dx)
  // intervals no cut may fall in (an open end's zones and their reach: each end's particles,
  // its inflow, removal and fits on one rank); a cut inside moves to the nearer edge
  std::vector<std::array<double, 2>> keep_out;
};

struct DecompositionStats {
  std::int64_t exchanges = 0;      // between-step migrations + halo formations
  std::int64_t refreshes = 0;      // halo refreshes (one per right-hand side)
  std::int64_t migrated = 0;       // particles this rank sent to another
  std::int64_t halo_sum = 0;       // sum over exchanges of this rank's halo copies
  std::int64_t messages = 0;       // point-to-point messages sent by refreshes
  double refresh_bytes = 0.0;      // bytes sent by refreshes
  double exchange_bytes = 0.0;     // bytes sent between steps (migration + halos)
  std::int64_t balancings = 0;
  void serialize(Archive& a) {
    a(exchanges), a(refreshes), a(migrated), a(halo_sum), a(messages), a(refresh_bytes);
    a(exchange_bytes), a(balancings);
  }
};

// One load balancing: the time, the cuts after it, each rank's work since the last and
// its owned particles (decomposition.csv)
struct BalanceRecord {
  double t = 0.0;
  std::vector<double> cuts, work, particles;
};

class StripDecomposition {
 public:
  StripDecomposition(const Communicator& comm, DecompositionConfig config);

  // From the start state, the same on every rank: cuts at equal counts of water; this rank
  // keeps its strip's water, its ghosts and its halo (the solver's particles).
  void distribute(Solver& s);
  // Before every right-hand side: the halo copies take their owners' current state.
  void refresh(Particles& P);
  // Between steps: migration, the ghosts of the strip (after the cuts moved) and the halos.
  void exchange(Solver& s);
  // Between steps, after exchange(): this step's work [s] on this rank; every
  // balance_every steps the cuts move (collective).
  void balance(double t, double work_seconds, const Particles& P);
  // The solver reordered its particles (Solver::on_permute): new index n holds old perm[n].
  void permuted(const std::vector<std::size_t>& perm);

  int owner(double x) const;  // the rank whose strip holds x
  bool owns(double x) const { return owner(x) == comm_.rank(); }
  const std::vector<double>& cuts() const { return cuts_; }  // size + 1; -inf, ..., +inf
  const DecompositionStats& stats() const { return stats_; }
  const std::vector<BalanceRecord>& history() const { return history_; }
  std::size_t halo_count() const;  // this rank's halo copies now
  const Communicator& comm() const { return comm_; }
  const DecompositionConfig& config() const { return cfg_; }
  void serialize(Archive& a);

 private:
  void form_halo(Particles& P, std::vector<double>& du, std::vector<double>& dw, std::vector<double>& drho,
                 bool carry);
  void keep_cuts_out();
  void select_ghosts(Particles& P, std::vector<double>& du, std::vector<double>& dw, std::vector<double>& drho,
                     bool carry);
  bool near_strip(double x) const {
    return x >= cuts_[comm_.rank()] - cfg_.halo && x < cuts_[comm_.rank() + 1] + cfg_.halo;
  }
  const Communicator& comm_;
  DecompositionConfig cfg_;
  std::vector<double> cuts_;
  bool cuts_moved_ = true;  // the ghosts of the strip are to be selected again
  // the ids of the walls' ghosts (sorted): the strip's are among the particles
  std::vector<std::int64_t> ghost_id_;
  // halo: per rank q, the indices of the owned particles sent to q, and of the copies from q
  std::vector<std::vector<std::size_t>> send_idx_, recv_idx_;
  std::vector<std::vector<double>> send_buf_, recv_buf_;
  std::vector<std::size_t> inverse_;
  double work_ = 0.0;  // since the last balancing
  std::int64_t steps_ = 0;
  DecompositionStats stats_;
  std::vector<BalanceRecord> history_;
};

}  // namespace hywave::sph

#pragma once
// Particles in struct-of-arrays form (the hot loops read one field at a time).
// Every particle carries a kind and a unique id; insertion appends, removal compacts
// the arrays (order is not kept: the cell sort reorders every step anyway).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/archive.hpp"

namespace hywave::sph {

enum class Kind : std::uint8_t {
  fluid = 0,       // ordinary fluid particle
  ghost = 1,       // fixed ghost particle inside a solid wall (Marrone et al. 2011)
  open = 2,        // open-boundary particle (coupling)
  relaxation = 3,  // relaxation-zone particle (coupling)
  halo = 4,        // a copy of a neighbouring strip's water (sph/decomposition.hpp): not
                   // integrated here, its state refreshed from its owner before every RHS
};

// Water of any kind (everything but the ghosts inside the walls): what gauges, probes and
// the ghosts' interpolation read.
inline bool is_water(Kind k) { return k != Kind::ghost; }
// The water this rank owns (not a halo copy): what mass, momentum, energy and counts sum.
inline bool owned_water(Kind k) { return k != Kind::ghost && k != Kind::halo; }

struct Particles {
  std::vector<double> x, z;     // position [m]
  std::vector<double> u, w;     // velocity [m/s]
  std::vector<double> rho;      // density [kg/m^3]
  std::vector<double> p;        // pressure [Pa] (from the equation of state)
  std::vector<double> m;        // mass [kg per m of width]
  std::vector<Kind> kind;
  std::vector<std::uint8_t> free_surface;  // 1 if detected as free surface
  std::vector<std::int64_t> id;
  // above every id held: under MPI the same on every rank (the open boundaries hand out the
  // ids of their new particles in the order one rank does: coupling/open_boundary.cpp)
  std::int64_t next_id = 0;
  // Bumped by add, remove and permute: indices held elsewhere (neighbour lists, cell
  // lists) are stale once it changes. The solver rebuilds its lists when it does.
  std::uint64_t layout = 0;

  std::size_t size() const { return x.size(); }
  // Appends one particle and returns its index.
  std::size_t add(double x, double z, double u, double w, double rho, double m, Kind k);
  // Appends a particle that keeps its id and state (one from another rank:
  // sph/decomposition.hpp); next_id is left as it is (the id is its owner's to hand out).
  std::size_t append(double x, double z, double u, double w, double rho, double p, double m, Kind k,
                     std::uint8_t free_surface, std::int64_t id);
  // Removes the particles at the given indices (any order, no duplicates), compacting.
  void remove(std::vector<std::size_t> indices);
  // The same, sorting `indices` in place (a caller's buffer: no allocation).
  void remove_in_place(std::vector<std::size_t>& indices);
  // Applies a permutation: new index n holds old particle perm[n].
  void permute(const std::vector<std::size_t>& perm);
  // Buffers that a permutation swaps with each array: kept by the caller between calls,
  // they make a permutation of particles of an unchanged count allocate nothing.
  struct PermuteBuffers {
    std::vector<double> real;
    std::vector<Kind> kind;
    std::vector<std::uint8_t> flag;
    std::vector<std::int64_t> id;
  };
  void permute(const std::vector<std::size_t>& perm, PermuteBuffers& buffers);
  // Reserves capacity for n particles in every array.
  void reserve(std::size_t n);
  void serialize(Archive& a) {
    a.section("sph.particles");
    a(x), a(z), a(u), a(w), a(rho), a(p), a(m), a(kind), a(free_surface), a(id);
    a(next_id), a(layout);
  }
};

}  // namespace hywave::sph

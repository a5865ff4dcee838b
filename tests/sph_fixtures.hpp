#pragma once
// Particle sets shared by the SPH tests.
#include <random>

#include "sph/particles.hpp"
#include "sph/solver.hpp"

namespace hywave::sph::test {

// A block of fluid with a free surface, random position/velocity/density perturbations,
// and a layer of ghost particles below it (they act only as neighbours).
inline Particles perturbed_block(double dx, int nx, int nz, unsigned seed, bool ghosts = true) {
  Particles P;
  add_fluid_block(P, 0.0, nx * dx, 0.0, nz * dx, dx, 1000.0, 20.0, 9.81);
  if (ghosts)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < nx; ++i)
        P.add((i + 0.5) * dx, -(k + 0.5) * dx, 0.0, 0.0, 1000.0, 1000.0 * dx * dx, Kind::ghost);
  // a few splash particles above the surface (ill-conditioned B: the L = I fallback)
  for (int i = 0; i < 4; ++i)
    P.add((4 * i + 5.5) * dx, (nz + 1.5 + i % 2) * dx, 0.0, 0.0, 1000.0, 1000.0 * dx * dx,
          Kind::fluid);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    P.x[i] += 0.1 * dx * U(gen);
    P.z[i] += 0.1 * dx * U(gen);
    P.u[i] = 0.1 * U(gen);
    P.w[i] = 0.1 * U(gen);
    P.rho[i] *= 1.0 + 1e-3 * U(gen);
    P.p[i] = 400.0 * (P.rho[i] - 1000.0);
  }
  return P;
}

// A solver's configuration without gravity: the tests of the schemes' own properties.
inline SolverConfig weightless(Scheme scheme, double dx, KernelType kernel = KernelType::gaussian) {
  SolverConfig c;
  c.scheme = scheme;
  c.dx = dx;
  c.kernel = kernel;
  c.gz = 0.0;
  return c;
}

// A block of fluid at rest on the lattice of c.dx, at the uniform density c.rho0 (no
// gravity), filling [x0, x1] x [z0, z1].
inline Particles still_block(const SolverConfig& c, double x0, double x1, double z0, double z1) {
  Particles P;
  add_fluid_block(P, x0, x1, z0, z1, c.dx, c.rho0, c.c0, 0.0);
  return P;
}

}  // namespace hywave::sph::test

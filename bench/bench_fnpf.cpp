// `make bench`: cost of one FNPF time step on the paper's 40 m flume (d = 0.66 m,
// Stokes-2 H = 0.1 m, T = 2 s, generation 0-4 m, absorption 35-40 m, dt = 0.01 s), one
// thread, for nx = 450 ... 3600 at nz = 10 and orders 4 and 6: ms per step and GMRES
// iterations per solve (fastest of three chunks of steps). Not a test: the figures go to docs/performance.md.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "fnpf/tank.hpp"
#include "waves/wave_theory.hpp"

using namespace hywave;

int main(int argc, char** argv) {
  omp_set_num_threads(1);
  const double d = 0.66, g = 9.81, dt = 0.01;
  const int warm = 400;                         // 4 s: the wave front is in the tank
  const int measured = argc > 1 ? std::atoi(argv[1]) : 300;
  waves::WaveParams wp;
  wp.type = waves::WaveType::stokes2;
  wp.height = 0.1;
  wp.period = 2.0;
  auto th = waves::make_wave_theory(wp, d, g);
  const waves::WaveTheory* theory = th.get();
  std::printf("| nx x nz | order | ms/step | GMRES its/solve | us per node-step |\n|---|---|---|---|---|\n");
  for (int order : {4, 6}) {
    for (int nx : {450, 900, 1800, 2400, 3600}) {
      fnpf::TankConfig c;
      c.x_min = 0;
      c.x_max = 40;
      c.nx = nx;
      c.nz = 10;
      c.order = order;
      c.gravity = g;
      fnpf::Tank tank(c, [d](double) { return d; }, 0.0);
      auto zone = [](double x0, double x1, fnpf::ZoneKind kind, double beta, bool interior_at_max, double tau) {
        fnpf::RelaxationZone z;
        z.x_min = x0, z.x_max = x1, z.kind = kind, z.beta = beta, z.interior_at_max = interior_at_max, z.tau = tau;
        return z;
      };
      fnpf::RelaxationZone gen = zone(0.0, 4.0, fnpf::ZoneKind::generate, 3.5, true, 0.0);
      gen.target = [theory](double x, double t, double& eta, double& phi) {
        const double r = t < 4.0 ? 0.5 * (1 - std::cos(M_PI * t / 4.0)) : 1.0;
        const double e = theory->eta(x, t);
        eta = r * e;
        phi = r * theory->potential(x, e, t);
      };
      tank.add_zone(gen);
      // the case defaults of an absorb zone: beta 2, relaxation time T/10
      tank.add_zone(zone(35.0, 40.0, fnpf::ZoneKind::absorb, 2.0, false, 0.2));
      tank.set_state(std::vector<double>(nx, 0.0), std::vector<double>(nx, 0.0));
      double t = 0;
      for (int n = 0; n < warm; ++n, t += dt) tank.step(t, dt);
      // the machine is shared (a VM): report the fastest of three equal chunks
      const long s0 = tank.solver_stats().solves, i0 = tank.solver_stats().iterations;
      double best = 1e30;
      for (int chunk = 0; chunk < 3; ++chunk) {
        const auto w0 = std::chrono::steady_clock::now();
        for (int n = 0; n < measured / 3; ++n, t += dt) tank.step(t, dt);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        best = std::min(best, wall / (measured / 3));
      }
      const double its = double(tank.solver_stats().iterations - i0) / (tank.solver_stats().solves - s0);
      const double ms = 1e3 * best;
      std::printf("| %d x 10 | %d | %.2f | %.2f | %.3f |\n", nx, order, ms, its, 1e3 * ms / (nx * 10.0));
      std::fflush(stdout);
    }
  }
}

// SPH core throughput for a ~2e5-particle block of fluid with a free surface (no walls: it
// starts to fall/spread under gravity during the few steps), both schemes, both kernels,
// 1 and 2 threads: particle-steps per second, a step being the acoustic one (paper: a
// predictor-corrector step, two right-hand sides; dual: a sub-step, one right-hand side,
// the advection step's forming shared among its sub-steps), and simulated seconds per
// wall hour (the dual sub-step is 2.4 times the paper step: cfl 0.6 against 0.25).
// Usage: hywave_bench_sph [steps=6] [nx=630] [nz=320] [max_threads=2]
// (steps: paper steps, or dual advection steps)
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/timer.hpp"
#include "sph/solver.hpp"

using namespace hywave;
using namespace hywave::sph;

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 6;
  const int nx = argc > 2 ? std::atoi(argv[2]) : 630, nz = argc > 3 ? std::atoi(argv[3]) : 320;
  const int max_threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const double dx = 0.01, depth = nz * dx;
  std::printf("SPH core bench: %d x %d = %d particles, dx = %g m, %d steps (+1 warm-up)\n", nx,
              nz, nx * nz, dx, steps);
  std::printf("%-6s %-12s %7s %11s %14s %12s %7s %7s %7s\n", "scheme", "kernel", "threads",
              "neighbours", "particle-st/s", "sim s/wall h", "rhs %", "nbr %", "integ %");
  for (Scheme scheme : {Scheme::paper, Scheme::dual})
  for (KernelType kt : {KernelType::gaussian, KernelType::wendland_c2}) {
    for (int threads = 1; threads <= max_threads; ++threads) {
      omp_set_num_threads(threads);
      SolverConfig c;
      c.scheme = scheme;
      c.dx = dx;
      c.kernel = kt;
      c.c0 = 10.0 * std::sqrt(9.81 * depth);
      Particles P;
      add_fluid_block(P, 0.0, nx * dx, 0.0, depth, dx, c.rho0, c.c0, 9.81);
      Solver S(c, std::move(P));
      S.step();  // warm-up (first sort, allocations)
      const SolverStats before = S.stats();
      const double t_start = S.time();
      const double t0 = wall_now();
      for (int s = 0; s < steps; ++s) S.step();
      const double wall = wall_now() - t0;
      const SolverStats& st = S.stats();
      const double substeps = double(st.substeps - before.substeps);
      const double per_step = double(st.particle_steps - before.particle_steps) /
                              double(st.steps - before.steps);
      const double ps = per_step * substeps / wall;
      const double sim_per_hour = (S.time() - t_start) / wall * 3600.0;
      auto pct = [&](const Stopwatch& a, const Stopwatch& b) {
        return 100.0 * (a.seconds() - b.seconds()) / wall;
      };
      std::printf("%-6s %-12s %7d %11.1f %14.3e %12.1f %7.1f %7.1f %7.1f\n",
                  scheme == Scheme::dual ? "dual" : "paper", Kernel::name(kt), threads,
                  st.mean_neighbours, ps, sim_per_hour, pct(st.rhs, before.rhs),
                  pct(st.neighbours, before.neighbours),
                  pct(st.integration, before.integration));
    }
  }
  return 0;
}

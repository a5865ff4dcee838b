// SPH core throughput: particle-steps per second of Solver::step (two delta-SPH RHS
// evaluations, Monaghan predictor-corrector) for a ~2e5-particle block of fluid with a
// free surface (no walls: it starts to fall/spread under gravity during the few steps),
// both kernels, 1 and 2 threads. Usage: hywave_bench_sph [steps=6] [nx=630] [nz=320]
// [max_threads=2]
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
  std::printf("%-12s %7s %11s %14s %9s %9s %9s\n", "kernel", "threads", "neighbours",
              "particle-st/s", "rhs %", "nbr %", "integ %");
  for (KernelType kt : {KernelType::gaussian, KernelType::wendland_c2}) {
    for (int threads = 1; threads <= max_threads; ++threads) {
      omp_set_num_threads(threads);
      SolverConfig c;
      c.dx = dx;
      c.kernel = kt;
      c.c0 = 10.0 * std::sqrt(9.81 * depth);
      Particles P;
      add_fluid_block(P, 0.0, nx * dx, 0.0, depth, dx, c.rho0, c.c0, 9.81);
      Solver S(c, std::move(P));
      S.step();  // warm-up (first sort, allocations)
      const SolverStats before = S.stats();
      const double t0 = wall_now();
      for (int s = 0; s < steps; ++s) S.step();
      const double wall = wall_now() - t0;
      const SolverStats& st = S.stats();
      const double ps = double(st.particle_steps - before.particle_steps) / wall;
      auto pct = [&](const Stopwatch& a, const Stopwatch& b) {
        return 100.0 * (a.seconds() - b.seconds()) / wall;
      };
      std::printf("%-12s %7d %11.1f %14.3e %9.1f %9.1f %9.1f\n", Kernel::name(kt), threads,
                  st.mean_neighbours, ps, pct(st.rhs, before.rhs),
                  pct(st.neighbours, before.neighbours),
                  pct(st.integration, before.integration));
    }
  }
  return 0;
}

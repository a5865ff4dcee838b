// Convergence of the linear standing-wave period (kh = 1, walled tank of one wavelength)
// with x and sigma refined together, for stencil orders 2, 4, 6: the table of
// docs/validation.md. Run by tools/validate.sh; not a test.
#include <cmath>
#include <cstdio>

#include "fnpf/tank.hpp"

using namespace hywave::fnpf;

static double period_error(int ppw, int nz, int order) {
  const double g = 9.81, h = 1.0, k = 1.0, L = 2 * M_PI;
  TankConfig c;
  c.x_min = 0;
  c.x_max = L;
  c.nx = ppw + 1;
  c.nz = nz;
  c.order = order;
  c.solver.tolerance = 1e-13;
  c.solver.max_iterations = 200;
  Tank tank(c, [h](double) { return h; }, 0.0);
  std::vector<double> eta(c.nx), phi(c.nx, 0.0);
  for (int i = 0; i < c.nx; ++i) eta[i] = 1e-5 * std::cos(k * tank.grid().x(i));
  tank.set_state(eta, phi);
  const double T = 2 * M_PI / std::sqrt(g * k * std::tanh(k * h));
  const int spp = 400;  // RK4 time error far below the spatial error
  const double dt = T / spp;
  double t = 0, prev = tank.eta()[0], first = -1, last = -1;
  int n_cross = 0;
  for (int n = 0; n < 3 * spp + 20; ++n) {
    tank.step(t, dt);
    t += dt;
    const double e = tank.eta()[0];
    if (prev > 0 && e <= 0) {
      const double tc = t - dt + dt * prev / (prev - e);
      if (first < 0) first = tc;
      last = tc;
      ++n_cross;
    }
    prev = e;
  }
  return ((last - first) / (n_cross - 1) - T) / T;
}

int main() {
  std::printf("| points/L | nz | order 2 | order 4 | order 6 |\n|---|---|---|---|---|\n");
  const int ppw[] = {8, 16, 32, 64};
  const int nzs[] = {5, 9, 17, 33};
  for (int r = 0; r < 4; ++r) {
    std::printf("| %d | %d |", ppw[r], nzs[r]);
    for (int order : {2, 4, 6}) std::printf(" %.2e |", period_error(ppw[r], nzs[r], order));
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("\nthe default resolution (32 points/L, nz = 10, order 6): %.2e\n", period_error(32, 10, 6));
}

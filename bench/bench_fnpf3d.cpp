// The 3D FNPF (fnpf3d), three studies; not a test (the figures go to the report):
//   scaling      cost of one RK4 step and GMRES iterations per solve against the node count
//                (1e4 to 1e6), on the threads asked (default one): a standing wave (mode (m, m), 16 nodes per
//                wavelength, H/h = 0.1, kh = 1.57) in a walled basin that grows with the grid
//   convergence  error of the Laplace solution against the exact harmonic
//                Phi = cosh(k(z + h)) cos(kx x) cos(ky y) under a wavy surface, refined in
//                x, y and sigma together, and in each alone, orders 2, 4, 6
//   oblique      a relaxation zone generating a linear wave at 30 degrees in a periodic-in-y
//                channel: crest direction and height against theory
// Usage: hywave_bench_fnpf3d [scaling|convergence|oblique|all] [max nodes] [threads]
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <complex>
#include <cstring>
#include <ctime>
#include <vector>

#include "fnpf3d/tank3.hpp"
#include "waves/wave_theory.hpp"

using namespace hywave;
using namespace hywave::fnpf3d;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the whole process (all threads), s
double process_cpu_seconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void scaling(double max_nodes) {
  const double h = 1.0, g = 9.81, dx = 0.25, L = 16 * dx, k = 2 * M_PI / L * std::sqrt(2.0);
  const double T = 2 * M_PI / std::sqrt(g * k * std::tanh(k * h)), dt = T / 32;
  std::printf("| nx x ny x nz | nodes | MG levels | ms/step | GMRES its/solve | max its | us per node-step "
              "| CPU us per node-step (all threads) |\n|---|---|---|---|---|---|---|---|\n");
  for (int m : {32, 64, 128, 256, 320}) {
    const int nx = m + 1, nz = 10;
    if (double(nx) * nx * nz > max_nodes) break;
    Tank3Config c;
    c.x_min = 0, c.x_max = m * dx, c.nx = nx, c.y_min = 0, c.y_max = m * dx, c.ny = nx, c.nz = nz;
    c.gravity = g;
    Tank3 tank(c, [h](double, double) { return h; });
    const Grid3& gr = tank.grid();
    std::vector<double> eta(nx * nx), phi(nx * nx, 0.0);
    const double kx = 2 * M_PI / L;
    for (int j = 0; j < nx; ++j)
      for (int i = 0; i < nx; ++i) eta[j * nx + i] = 0.05 * h * std::cos(kx * gr.x(i)) * std::cos(kx * gr.y(j));
    tank.set_state(eta, phi);
    double t = 0;
    for (int n = 0; n < 4; ++n, t += dt) tank.step(t, dt);  // the initial guesses' history
    const long s0 = tank.solver_stats().solves, i0 = tank.solver_stats().iterations;
    const int chunk = std::max(1, static_cast<int>(2e6 / (double(nx) * nx * nz)));
    double best = 1e30, best_cpu = 1e30;
    for (int r = 0; r < 3; ++r) {  // the machine is shared: the fastest of three chunks
      const auto w0 = std::chrono::steady_clock::now();
      const double c0 = process_cpu_seconds();
      for (int n = 0; n < chunk; ++n, t += dt) tank.step(t, dt);
      best = std::min(best, seconds_since(w0) / chunk);
      best_cpu = std::min(best_cpu, (process_cpu_seconds() - c0) / chunk);
    }
    const auto& st = tank.solver_stats();
    const double its = double(st.iterations - i0) / (st.solves - s0), nodes = double(nx) * nx * nz;
    std::printf("| %d x %d x %d | %.3g | %d | %.2f | %.2f | %d | %.3f | %.3f |\n", nx, nx, nz, nodes,
                tank.solver().preconditioner().levels(), 1e3 * best, its, st.max_iterations, 1e6 * best / nodes,
                1e6 * best_cpu / nodes);
    std::fflush(stdout);
  }
}

// max |Phi - exact| over the nodes for an n-cell x and y grid and nz levels
double laplace_error(int nxy, int nz, int order) {
  const double h = 1.0, L = 2 * M_PI, kx = 1.0, ky = 1.0, k = std::sqrt(kx * kx + ky * ky);
  Tank3Config c;
  c.x_min = 0, c.x_max = L, c.nx = nxy + 1, c.y_min = 0, c.y_max = L, c.ny = nxy + 1, c.nz = nz;
  c.order = order;
  c.solver.tolerance = 1e-13;
  c.solver.max_iterations = 300;
  Tank3 tank(c, [h](double, double) { return h; });
  const Grid3& g = tank.grid();
  const int ns = g.surface_nodes();
  std::vector<double> eta(ns), phi(ns);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double cc = std::cos(kx * g.x(i)) * std::cos(ky * g.y(j));
      eta[j * g.nx + i] = 0.1 * cc;
      phi[j * g.nx + i] = std::cosh(k * (eta[j * g.nx + i] + h)) * cc;
    }
  tank.set_state(eta, phi);
  double e = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i)
      for (int q = 0; q < g.nz; ++q) {
        const double z = g.sigma()[q] * (eta[j * g.nx + i] + h) - h;
        const double exact = std::cosh(k * (z + h)) * std::cos(kx * g.x(i)) * std::cos(ky * g.y(j));
        e = std::max(e, std::abs(tank.Phi()[static_cast<std::size_t>(g.col(i, j)) * g.nz + q] - exact));
      }
  return e;
}

void convergence() {
  std::printf("Laplace solution error, exact harmonic under eta = 0.1 cos x cos y (kh = 1.41):\n");
  std::printf("| order | refined | grid (cells x cells x levels) | max error | observed order |\n|---|---|---|---|---|\n");
  for (int order : {2, 4, 6}) {
    // all together: x, y cells n and sigma levels n/2 + 1
    double prev = 0;
    for (int n : {8, 16, 32}) {
      if (order == 6 && n == 8) continue;  // 7 nodes per direction at least
      const double e = laplace_error(n, n / 2 + 1, order);
      std::printf("| %d | x, y, sigma | %d x %d x %d | %.3e | %s |\n", order, n, n, n / 2 + 1, e,
                  prev > 0 ? fmt::format("{:.2f}", std::log2(prev / e)).c_str() : "");
      prev = e;
    }
    // horizontal alone (sigma fine), sigma alone (horizontal fine)
    prev = 0;
    for (int n : {8, 16, 32}) {
      if (order == 6 && n == 8) continue;
      const double e = laplace_error(n, 33, order);
      std::printf("| %d | x, y | %d x %d x 33 | %.3e | %s |\n", order, n, n, e,
                  prev > 0 ? fmt::format("{:.2f}", std::log2(prev / e)).c_str() : "");
      prev = e;
    }
    prev = 0;
    for (int nz : {5, 9, 17}) {
      const double e = laplace_error(64, nz, order);
      std::printf("| %d | sigma | 64 x 64 x %d | %.3e | %s |\n", order, nz, e,
                  prev > 0 ? fmt::format("{:.2f}", std::log2(prev / e)).c_str() : "");
      prev = e;
    }
    std::fflush(stdout);
  }
}

// The oblique wave of tests/test_fnpf3d.cpp (Fnpf3Oblique) at a chosen resolution: height
// H = 0.01 m, T = 1 s, h = 0.5 m (kh = 2.08), theta = 30 degrees, a channel 6 L long and
// L/sin(theta) wide (periodic in y), generation over [0, 1.5 L], absorption over [4 L, 6 L];
// over the last period the complex amplitude of eta at each node of x in [2 L, 3.5 L].
void oblique_case(int per_L, int nz, bool clustered, int periods, int per_period) {
  const double h = 0.5, g = 9.81, T = 1.0, H = 0.01, theta = M_PI / 6;
  const double omega = 2 * M_PI / T, k = waves::wavenumber(omega, h, g), L = 2 * M_PI / k;
  Tank3Config c;
  c.x_min = 0, c.x_max = 6 * L, c.nx = 6 * per_L + 1, c.y_min = 0, c.y_max = 2 * L, c.ny = 2 * per_L;
  c.nz = nz, c.clustered = clustered, c.y_sides = Side::periodic, c.gravity = g;
  Tank3 tank(c, [h](double, double) { return h; });
  Zone3 gen;
  gen.x_min = 0, gen.x_max = 1.5 * L, gen.kind = fnpf::ZoneKind::generate, gen.interior_at_max = true;
  gen.target = airy_target(H, T, theta, h, g, 2 * T);
  tank.add_zone(gen);
  Zone3 abs;
  abs.x_min = 4 * L, abs.x_max = 6 * L, abs.kind = fnpf::ZoneKind::absorb, abs.interior_at_max = false;
  abs.beta = 2.0, abs.tau = T / 10;
  tank.add_zone(abs);
  const Grid3& gr = tank.grid();
  const int ns = gr.surface_nodes();
  tank.set_state(std::vector<double>(ns, 0.0), std::vector<double>(ns, 0.0));
  const double dt = T / per_period;
  std::vector<std::complex<double>> Z(ns);
  double t = 0;
  const auto w0 = std::chrono::steady_clock::now();
  for (int n = 0; n < periods * per_period; ++n) {
    tank.step(t, dt);
    t += dt;
    if (n >= (periods - 1) * per_period)
      for (int q = 0; q < ns; ++q) Z[q] += tank.eta()[q] * std::exp(std::complex<double>(0, omega * t)) * (2.0 / per_period);
  }
  double amp = 0, kx = 0, ky = 0, amin = 1e30, amax = 0;
  int count = 0;
  for (int j = 0; j < gr.ny; ++j)
    for (int i = 0; i < gr.nx - 1; ++i) {
      if (gr.x(i) < 2 * L || gr.x(i) > 3.5 * L) continue;
      const int q = j * gr.nx + i, qy = ((j + 1) % gr.ny) * gr.nx + i;
      amp += std::abs(Z[q]), amin = std::min(amin, std::abs(Z[q])), amax = std::max(amax, std::abs(Z[q]));
      kx += std::arg(Z[q + 1] / Z[q]) / gr.dx;
      ky += std::arg(Z[qy] / Z[q]) / gr.dy;
      ++count;
    }
  amp /= count, kx /= count, ky /= count;
  const auto& st = tank.solver_stats();
  std::printf("| %d | %d%s | %d | %.3f | %.4f | %.4f | %.4f | %.4f | %.2f | %.1f |\n", per_L, nz,
              clustered ? " (clustered)" : "", per_period, std::atan2(ky, kx) * 180 / M_PI, 2 * amp / H,
              2 * amin / H, 2 * amax / H, std::hypot(kx, ky) / k,
              double(st.iterations) / st.solves, seconds_since(w0));
  std::fflush(stdout);
}

void oblique() {
  std::printf("oblique wave, theta = 30 deg, kh = 2.08, H/L = 0.0066:\n"
              "| nodes per L | nz | steps per T | direction (deg) | H / theory | min | max | k / k_theory | GMRES its | s |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  oblique_case(12, 7, false, 8, 24);
  oblique_case(12, 8, true, 8, 24);
  oblique_case(16, 8, true, 8, 32);
  oblique_case(16, 10, true, 10, 32);
  oblique_case(24, 10, true, 10, 48);
}

}  // namespace

int main(int argc, char** argv) {
  const char* what = argc > 1 ? argv[1] : "all";
  const double max_nodes = argc > 2 ? std::atof(argv[2]) : 1.1e6;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  omp_set_num_threads(std::max(1, threads));
  std::printf("OpenMP threads: %d\n", omp_get_max_threads());
  const bool all = std::strcmp(what, "all") == 0;
  if (all || std::strcmp(what, "scaling") == 0) scaling(max_nodes);
  if (all || std::strcmp(what, "convergence") == 0) convergence();
  if (all || std::strcmp(what, "oblique") == 0) oblique();
}

#include "sph/free_surface.hpp"

#include <cmath>
#include <vector>

namespace hywave::sph {

FreeSurfaceStats detect_free_surface(Particles& P, const CellList& cells, const Kernel& K) {
  const std::size_t n = P.size();
  const double h = K.h(), sup2 = K.support() * K.support(), s2h = std::sqrt(2.0) * h;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    P.free_surface[i] = 0;
    if (!is_water(P.kind[i])) continue;
    const double xi = P.x[i], zi = P.z[i];
    double a11 = 0, a12 = 0, a21 = 0, a22 = 0, gx = 0, gz = 0;
    cells.for_each_near(xi, zi, [&](std::size_t j) {
      if (j == i) return;
      const double rx = P.x[j] - xi, rz = P.z[j] - zi, r2 = rx * rx + rz * rz;
      if (r2 >= sup2) return;
      const double V = P.m[j] / P.rho[j], F = K.F(r2);
      const double dWx = -F * rx, dWz = -F * rz;  // grad_i W_ij = F (r_i - r_j)
      a11 += rx * dWx * V;
      a12 += rx * dWz * V;
      a21 += rz * dWx * V;
      a22 += rz * dWz * V;
      gx += dWx * V;
      gz += dWz * V;
    });
    // smallest eigenvalue of the (nearly symmetric) 2x2 matrix A: of its symmetric part
    const double s12 = 0.5 * (a12 + a21), tr = a11 + a22;
    const double disc = std::sqrt(0.25 * (a11 - a22) * (a11 - a22) + s12 * s12);
    const double lambda = 0.5 * tr - disc;
    if (lambda <= 0.2) {
      P.free_surface[i] = 1;
      ++count;
      continue;
    }
    if (lambda >= 0.75) continue;
    // normal from the renormalised gradient of the kernel sum, B = A^-1
    const double det = a11 * a22 - a12 * a21;
    double nx = -(a22 * gx - a12 * gz) / det, nz = -(-a21 * gx + a11 * gz) / det;
    const double len = std::hypot(nx, nz);
    if (!(len > 0)) continue;
    nx /= len;
    nz /= len;
    const double tx = -nz, tz = nx;
    const double Tx = xi + h * nx, Tz = zi + h * nz;
    bool covered = false;
    cells.for_each_near(xi, zi, [&](std::size_t j) {
      if (covered || j == i) return;
      const double rx = P.x[j] - xi, rz = P.z[j] - zi, r = std::hypot(rx, rz);
      if (r * r >= sup2) return;
      const double qx = P.x[j] - Tx, qz = P.z[j] - Tz;
      if (r >= s2h) covered = std::hypot(qx, qz) < h;
      else covered = std::abs(nx * qx + nz * qz) + std::abs(tx * qx + tz * qz) < h;
    });
    if (!covered) {
      P.free_surface[i] = 1;
      ++count;
    }
  }
  return {count};
}

}  // namespace hywave::sph

#include "sph/gauge.hpp"

#include "sph/rhs.hpp"

#include <cmath>
#include <limits>

namespace hywave::sph {

double fluid_fraction(const Particles& P, const CellList& cells, const Kernel& K, double x, double z) {
  const double sup2 = K.support() * K.support();
  double s = 0.0;
  cells.for_each_near(x, z, [&](std::size_t j) {
    if (!is_water(P.kind[j])) return;
    const double rx = P.x[j] - x, rz = P.z[j] - z, r2 = rx * rx + rz * rz;
    if (r2 < sup2) s += K.W(r2) * P.m[j] / P.rho[j];
  });
  return s;
}

double surface_elevation(const Particles& P, const CellList& cells, const Kernel& K, double x,
                         double dx, double z_bottom) {
  // highest fluid particle within one support of x: the scan starts one support above it
  const double sup = K.support();
  double ztop = -std::numeric_limits<double>::infinity();
  cells.for_each_in_columns(x, [&](std::size_t j) {
    if (is_water(P.kind[j]) && std::abs(P.x[j] - x) < sup) ztop = std::max(ztop, P.z[j]);
  });
  if (!std::isfinite(ztop)) return std::nan("");
  const double step = 0.25 * dx;
  double z_prev = ztop + sup, f_prev = fluid_fraction(P, cells, K, x, z_prev);
  for (double z = z_prev - step; z >= z_bottom; z -= step) {
    const double f = fluid_fraction(P, cells, K, x, z);
    if (f >= 0.5) return z + (f - 0.5) / (f - f_prev) * step;  // f_prev < 0.5 <= f
    z_prev = z;
    f_prev = f;
  }
  return std::nan("");
}

bool sample_point(const Particles& P, const CellList& cells, const Kernel& K, double x, double z,
                  double& p, double& u, double& w) {
  const double sup2 = K.support() * K.support();
  double s = 0, sp = 0, su = 0, sw = 0;
  cells.for_each_near(x, z, [&](std::size_t j) {
    if (!is_water(P.kind[j])) return;
    const double rx = P.x[j] - x, rz = P.z[j] - z, r2 = rx * rx + rz * rz;
    if (r2 >= sup2) return;
    const double wv = K.W(r2) * P.m[j] / P.rho[j];
    s += wv;
    sp += wv * P.p[j];
    su += wv * P.u[j];
    sw += wv * P.w[j];
  });
  if (!(s > 0)) return false;
  p = sp / s;
  u = su / s;
  w = sw / s;
  return true;
}

double column_surface(const Particles& P, const CellList& cells, double x, double h,
                      double z_bed, double x_left, double x_right) {
  constexpr double cut = 3.5;  // in h: the sampled Gaussian sums to 1 within 1.3e-6
  const double reach = cut * h, inv_h = 1.0 / h;
  // mirror images about an end within reach (the wall's symmetry, eta_x = 0 there)
  const bool img_l = x - x_left < 2.0 * reach, img_r = x_right - x < 2.0 * reach;
  double s = 0.0;
  bool any = false;
  auto add = [&](double xj, double V) {
    const double q = (xj - x) * inv_h;
    if (std::abs(q) < cut) s += std::exp(-q * q) * V;
  };
  cells.for_each_in_columns(x, reach, [&](std::size_t j) {
    if (!is_water(P.kind[j])) return;
    const double V = P.m[j] / P.rho[j];
    add(P.x[j], V);
    if (img_l) add(2.0 * x_left - P.x[j], V);
    if (img_r) add(2.0 * x_right - P.x[j], V);
    any = any || std::abs(P.x[j] - x) < reach;
  });
  if (!any) return std::nan("");
  return z_bed + s / (std::sqrt(M_PI) * h * std::erf(cut));
}

bool surface_feedback(const Particles& P, const CellList& cells, const Kernel& K, double x,
                      double dx, double z_bottom, double& eta, double& u, double& w) {
  eta = surface_elevation(P, cells, K, x, dx, z_bottom);
  if (!std::isfinite(eta)) return false;
  return surface_velocity(P, cells, K, x, eta, u, w);
}

bool surface_velocity(const Particles& P, const CellList& cells, const Kernel& K, double x,
                      double eta, double& u, double& w) {
  const double sup2 = K.support() * K.support();
  double s = 0.0, su = 0.0, sw = 0.0;
  cells.for_each_near(x, eta, [&](std::size_t j) {
    // the moving water (not the open particles'); a halo copy as its owner (a copy of an
    // open particle does not occur: the cuts keep clear of the open zones)
    if (!integrated(P.kind[j]) && P.kind[j] != Kind::halo) return;
    const double rx = P.x[j] - x, rz = P.z[j] - eta, r2 = rx * rx + rz * rz;
    if (r2 >= sup2) return;
    const double wv = K.W(r2) * P.m[j] / P.rho[j];
    s += wv;
    su += wv * P.u[j];
    sw += wv * P.w[j];
  });
  if (!(s > 0)) return false;
  u = su / s;
  w = sw / s;
  return true;
}

}  // namespace hywave::sph

#include "sph/structure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sph/node_fit.hpp"
#include "sph/fluid.hpp"

namespace hywave::sph {

Structures::Structures(std::vector<Body> bodies, StructureSettings settings)
    : bodies_(std::move(bodies)), s_(settings) {
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const auto& poly = bodies_[b].polygon;
    const std::size_t n = poly.size();
    if (n < 3) throw std::invalid_argument("structure '" + bodies_[b].name + "': a polygon needs at least 3 points");
    double area2 = 0.0, cx = 0.0, cz = 0.0;
    double x0 = poly[0][0], x1 = x0, z0 = poly[0][1], z1 = z0;
    for (std::size_t k = 0; k < n; ++k) {
      const auto& p = poly[k];
      const auto& q = poly[(k + 1) % n];
      const double c = p[0] * q[1] - q[0] * p[1];
      area2 += c;
      cx += (p[0] + q[0]) * c;
      cz += (p[1] + q[1]) * c;
      x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
      z0 = std::min(z0, p[1]), z1 = std::max(z1, p[1]);
    }
    if (!(area2 > 0.0))
      throw std::invalid_argument("structure '" + bodies_[b].name +
                                  "': the polygon is clockwise or has no area (give its points "
                                  "counter-clockwise, the body on their left)");
    centroid_.push_back({cx / (3.0 * area2), cz / (3.0 * area2)});
    bbox_.push_back({x0, x1, z0, z1});
    const int first = static_cast<int>(features_.size());
    std::vector<std::array<double, 2>> t(n);
    for (std::size_t k = 0; k < n; ++k) {
      const auto& p = poly[k];
      const auto& q = poly[(k + 1) % n];
      const double len = std::hypot(q[0] - p[0], q[1] - p[1]);
      if (!(len > 0.0))
        throw std::invalid_argument("structure '" + bodies_[b].name + "': two equal consecutive points");
      t[k] = {(q[0] - p[0]) / len, (q[1] - p[1]) / len};
      Feature f;
      f.body = static_cast<int>(b);
      f.ax = p[0], f.az = p[1], f.bx = q[0], f.bz = q[1];
      f.nx = t[k][1], f.nz = -t[k][0];  // outward for a counter-clockwise polygon
      features_.push_back(f);
    }
    for (std::size_t k = 0; k < n; ++k) {  // convex vertices: a left turn from edge k-1 to k
      const auto& t0 = t[(k + n - 1) % n];
      const auto& t1 = t[k];
      if (t0[0] * t1[1] - t0[1] * t1[0] <= 1e-12) continue;
      Feature f;
      f.body = static_cast<int>(b);
      f.vertex = true;
      f.ax = f.bx = poly[k][0], f.az = f.bz = poly[k][1];
      const double nx = t0[1] + t1[1], nz = -t0[0] - t1[0], len = std::hypot(nx, nz);
      f.nx = nx / len, f.nz = nz / len;
      features_.push_back(f);
    }
    body_features_.push_back({first, static_cast<int>(features_.size())});
  }
  if (features_.size() >= 0x7fff) throw std::invalid_argument("structures: too many polygon points");
}

double Structures::distance_to(const Feature& f, double x, double z) const {
  if (f.vertex) return std::hypot(x - f.ax, z - f.az);
  const double ex = f.bx - f.ax, ez = f.bz - f.az, len2 = ex * ex + ez * ez;
  const double t = ((x - f.ax) * ex + (z - f.az) * ez) / len2;
  if (t >= 0.0 && t <= 1.0) return std::abs((x - f.ax) * f.nx + (z - f.az) * f.nz);
  // beyond an end: that end's distance, a hair longer, so that a convex vertex there (whose
  // own distance is the same) is the nearest feature
  const double px = t < 0.0 ? f.ax : f.bx, pz = t < 0.0 ? f.az : f.bz;
  return std::hypot(x - px, z - pz) * (1.0 + 1e-12) + 1e-15;
}

int Structures::nearest_feature(int b, double x, double z, double& distance) const {
  int best = -1;
  distance = std::numeric_limits<double>::infinity();
  for (int k = body_features_[b].first; k < body_features_[b].second; ++k) {
    const double d = distance_to(features_[k], x, z);
    if (d < distance) distance = d, best = k;
  }
  return best;
}

bool Structures::in_polygon(int b, double x, double z) const {
  const auto& bb = bbox_[b];
  if (x < bb[0] || x > bb[1] || z < bb[2] || z > bb[3]) return false;
  const auto& poly = bodies_[b].polygon;
  bool in = false;
  for (std::size_t k = 0, m = poly.size() - 1; k < poly.size(); m = k++) {
    const auto& p = poly[k];
    const auto& q = poly[m];
    if ((p[1] > z) != (q[1] > z) && x < (q[0] - p[0]) * (z - p[1]) / (q[1] - p[1]) + p[0]) in = !in;
  }
  return in;
}

bool Structures::inside(double x, double z, double margin) const {
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    if (in_polygon(b, x, z)) return true;
    if (margin > 0.0) {
      double d;
      nearest_feature(b, x, z, d);
      if (d < margin) return true;
    }
  }
  return false;
}

bool Structures::mirror_out(double x, double z, const std::function<bool(double, double)>& water,
                            double& xo, double& zo) const {
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    if (!in_polygon(b, x, z)) continue;
    // the body's features nearest first; the first whose image lies in the water
    std::vector<std::pair<double, int>> order;
    for (int k = body_features_[b].first; k < body_features_[b].second; ++k)
      order.emplace_back(distance_to(features_[static_cast<std::size_t>(k)], x, z), k);
    std::sort(order.begin(), order.end());
    for (const auto& [d, k] : order) {
      double xi, zi;
      image(features_[static_cast<std::size_t>(k)], x, z, xi, zi);
      if (inside(xi, zi) || !water(xi, zi)) continue;
      xo = xi, zo = zi;
      return true;
    }
    return false;
  }
  return false;
}

void Structures::remap_nodes(const std::function<bool(double, double, double&, double&)>& remap) {
  for (std::size_t g = 0; g < node_x_.size(); ++g) {
    double xn, zn;
    if (remap(node_x_[g], node_z_[g], xn, zn)) node_x_[g] = xn, node_z_[g] = zn;
  }
}

void Structures::image(const Feature& f, double x, double z, double& xi, double& zi) {
  if (f.vertex) {
    xi = 2.0 * f.ax - x, zi = 2.0 * f.az - z;
  } else {
    const double depth = (f.ax - x) * f.nx + (f.az - z) * f.nz;  // > 0 inside
    xi = x + 2.0 * depth * f.nx, zi = z + 2.0 * depth * f.nz;
  }
}

bool Structures::on_side(const Feature& f, double xn, double zn, double x, double z) const {
  if (f.vertex) return (x - f.ax) * (xn - f.ax) + (z - f.az) * (zn - f.az) > 0.0;
  return (x - f.ax) * f.nx + (z - f.az) * f.nz > 0.0;
}

void Structures::create(Particles& P) {
  const double dx = s_.dx, sup = s_.support;
  first_id_ = P.next_id;
  const double m = s_.fluid.rho0 * dx * dx;
  for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
    const auto& bb = bbox_[b];
    const long i0 = static_cast<long>(std::floor((bb[0] - s_.x_origin) / dx)) - 1;
    const long i1 = static_cast<long>(std::ceil((bb[1] - s_.x_origin) / dx)) + 1;
    const long j0 = static_cast<long>(std::floor((bb[2] - s_.z_origin) / dx)) - 1;
    const long j1 = static_cast<long>(std::ceil((bb[3] - s_.z_origin) / dx)) + 1;
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const double x = s_.x_origin + (i + 0.5) * dx, z = s_.z_origin + (j + 0.5) * dx;
        if (!in_polygon(b, x, z)) continue;
        double depth;
        nearest_feature(b, x, z, depth);
        if (depth > sup) continue;  // no water sees it
        for (int k = body_features_[b].first; k < body_features_[b].second; ++k) {
          const Feature& f = features_[k];
          if (distance_to(f, x, z) > 2.0 * sup) continue;
          double xn, zn, mx = f.nx, mz = f.nz;
          image(f, x, z, xn, zn);
          if (f.vertex) {
            const double len = std::hypot(xn - f.ax, zn - f.az);
            if (!(len > 1e-9 * dx)) continue;
            mx = (xn - f.ax) / len, mz = (zn - f.az) / len;
          }
          P.add(x, z, 0.0, 0.0, s_.fluid.rho0, m, Kind::ghost);
          feature_.push_back(static_cast<std::uint16_t>(k + 1));
          node_x_.push_back(xn);
          node_z_.push_back(zn);
          mx_.push_back(mx);
          mz_.push_back(mz);
        }
      }
  }
}

void Structures::assign_regions(const Particles& P, std::vector<std::uint16_t>& region) const {
  const std::size_t n = P.size();
  region.assign(n, 0);
  const std::int64_t count = static_cast<std::int64_t>(feature_.size());
  const double reach = s_.reach;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::ghost) {
      const std::int64_t g = P.id[i] - first_id_;
      if (g >= 0 && g < count) region[i] = feature_[static_cast<std::size_t>(g)] | kGhostRegion;
      continue;
    }
    double best = reach;
    for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
      const auto& bb = bbox_[b];
      if (P.x[i] < bb[0] - reach || P.x[i] > bb[1] + reach || P.z[i] < bb[2] - reach ||
          P.z[i] > bb[3] + reach)
        continue;
      double d;
      const int k = nearest_feature(b, P.x[i], P.z[i], d);
      if (d < best) best = d, region[i] = static_cast<std::uint16_t>(k + 1);
    }
  }
}

void Structures::update(Particles& P, const CellList& cells, const Kernel& K) {
#pragma omp parallel
  update_shared(P, cells, K);
}

void Structures::update_shared(Particles& P, const CellList& cells, const Kernel& K) {
#pragma omp single
  if (P.layout != index_layout_ || P.size() != index_size_) {
    index_.clear();
    const std::int64_t count = static_cast<std::int64_t>(feature_.size());
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::ghost && P.id[i] >= first_id_ && P.id[i] < first_id_ + count)
        index_.push_back(i);
    index_layout_ = P.layout;
    index_size_ = P.size();
  }
  const double sup2 = K.support2(), gx = s_.gx, gz = s_.gz, dx2 = s_.dx * s_.dx, h = K.h();
  const Fluid& fluid = s_.fluid;
  const std::size_t ng = index_.size();
#pragma omp for schedule(static)
  for (std::size_t k = 0; k < ng; ++k) {
    const std::size_t i = index_[k];
    const std::size_t g = static_cast<std::size_t>(P.id[i] - first_id_);
    const Feature& f = features_[feature_[g] - 1u];
    const double xn = node_x_[g], zn = node_z_[g], mx = mx_[g], mz = mz_[g];
    // the node's distance from the feature (its edge's line; its vertex)
    const double d_node = f.vertex ? std::hypot(xn - f.ax, zn - f.az)
                                   : (xn - f.ax) * f.nx + (zn - f.az) * f.nz;
    double sw = 0.0, sp = 0.0, su = 0.0, sv = 0.0, sr = 0.0;
    LinearNodeFit fit;  // linear MLS about the node (node_fit.hpp)
    cells.for_each_near(xn, zn, [&](std::size_t j) {
      if (!is_water(P.kind[j])) return;
      const double dxj = P.x[j] - xn, dzj = P.z[j] - zn, r2 = dxj * dxj + dzj * dzj;
      if (r2 >= sup2 || !on_side(f, xn, zn, P.x[j], P.z[j])) return;
      const double wv = K.W(r2) * P.m[j] / P.rho[j];
      // the normal velocity carried linearly from zero at the wall, as the walls' ghosts
      // do (ghost_boundary.cpp): neighbour j at distance d_j contributes v_n,j d_node/d_j
      const double d_j = std::max(f.vertex ? std::hypot(P.x[j] - f.ax, P.z[j] - f.az)
                                            : d_node + dxj * mx + dzj * mz,
                                  0.25 * s_.dx);
      const double lose = (P.u[j] * mx + P.w[j] * mz) * (1.0 - d_node / d_j);
      sw += wv;
      sp += wv * (P.p[j] - P.rho[j] * (gx * dxj + gz * dzj));  // carried to the node
      su += wv * (P.u[j] - lose * mx);
      sv += wv * (P.w[j] - lose * mz);
      sr += wv * P.rho[j];
      if (s_.mls) {  // (the raw values: a linear fit has neither bias)
        const double fv[4] = {P.p[j], P.u[j], P.w[j], P.rho[j]};
        fit.add(wv, dxj / h, dzj / h, fv);
      }
    });
    double p = 0.0, un = 0.0, wn = 0.0, rhon = s_.fluid.rho0;
    if (sw > 0.0) un = su / sw, wn = sv / sw, rhon = sr / sw;
    double p_node = sw > 0.0 ? sp / sw : 0.0;
    if (s_.mls && sw > 0.0) {  // the MLS value where its rule allows, else Shepard's
      double* const out[4] = {&p_node, &un, &wn, &rhon};
      fit.apply(sw, out);
    }
    const double vn = un * mx + wn * mz;
    if (sw >= 0.3) {
      p = p_node + rhon * (gx * (P.x[i] - xn) + gz * (P.z[i] - zn));
      // free slip: an edge mirrors the normal velocity; a convex vertex, which has no
      // normal of its own, removes the component along its node's direction from it
      const double mirror = f.vertex ? 1.0 : 2.0;
      P.u[i] = un - mirror * vn * mx;
      P.w[i] = wn - mirror * vn * mz;
    } else {  // a splash, or above the surface: no pressure, no normal velocity
      P.u[i] = un - vn * mx;
      P.w[i] = wn - vn * mz;
    }
    P.p[i] = p;
    P.rho[i] = fluid.density(p);
    P.m[i] = P.rho[i] * dx2;
  }
}

std::size_t Structures::reflect_penetrating(Particles& P) const {
  std::size_t count = 0;
  const std::size_t n = P.size();
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < n; ++i) {
    if (!owned_water(P.kind[i])) continue;  // (a halo copy: its owner's)
    for (int b = 0; b < static_cast<int>(bodies_.size()); ++b) {
      if (!in_polygon(b, P.x[i], P.z[i])) continue;
      // the nearest edge: mirrored across it, the velocity into the body reversed
      double best = std::numeric_limits<double>::infinity();
      const Feature* e = nullptr;
      for (int k = body_features_[b].first; k < body_features_[b].second; ++k) {
        if (features_[k].vertex) continue;
        const double d = distance_to(features_[k], P.x[i], P.z[i]);
        if (d < best) best = d, e = &features_[k];
      }
      const double d = (e->ax - P.x[i]) * e->nx + (e->az - P.z[i]) * e->nz;
      P.x[i] += 2.0 * d * e->nx;
      P.z[i] += 2.0 * d * e->nz;
      const double vn = P.u[i] * e->nx + P.w[i] * e->nz;
      if (vn < 0.0) P.u[i] -= 2.0 * vn * e->nx, P.w[i] -= 2.0 * vn * e->nz;
      ++count;
      break;
    }
  }
  return count;
}

BodyForce Structures::pressure_load(int b, const std::function<double(double, double)>& p) const {
  BodyForce F;
  const double eps = 1e-6 * s_.dx;
  for (int k = body_features_[b].first; k < body_features_[b].second; ++k) {
    const Feature& f = features_[k];
    if (f.vertex) continue;
    const double ex = f.bx - f.ax, ez = f.bz - f.az, length = std::hypot(ex, ez);
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / (0.25 * s_.dx))));
    for (int q = 0; q < pieces; ++q) {  // the midpoint rule
      const double s = (q + 0.5) / pieces, xm = f.ax + s * ex, zm = f.az + s * ez;
      const double pm = p(xm + eps * f.nx, zm + eps * f.nz);
      if (pm == 0.0) continue;
      const double ds = length / pieces, fx = -pm * f.nx * ds, fz = -pm * f.nz * ds;  // on the body
      F.fx += fx;
      F.fz += fz;
      F.my += (zm - centroid_[b][1]) * fx - (xm - centroid_[b][0]) * fz;
    }
  }
  return F;
}

std::vector<BodyForce> Structures::forces(const Particles& P, const CellList& cells, const Kernel& K,
                                          const RhsParams& prm) const {
  std::vector<BodyForce> out(bodies_.size());
  const std::int64_t count = static_cast<std::int64_t>(feature_.size());
  const double sup2 = K.support2();
  for (std::size_t g_i = 0; g_i < P.size(); ++g_i) {
    if (P.kind[g_i] != Kind::ghost) continue;
    const std::int64_t g = P.id[g_i] - first_id_;
    if (g < 0 || g >= count) continue;
    const int region = feature_[static_cast<std::size_t>(g)];
    const int b = features_[region - 1].body;
    const double xg = P.x[g_i], zg = P.z[g_i], Vg = P.m[g_i] / P.rho[g_i];
    BodyForce& F = out[static_cast<std::size_t>(b)];
    cells.for_each_near(xg, zg, [&](std::size_t i) {
      if (!owned_water(P.kind[i])) return;  // (a halo copy's force is its owner's)
      const double rx = xg - P.x[i], rz = zg - P.z[i], r2 = rx * rx + rz * rz;
      if (r2 >= sup2 || r2 == 0.0) return;
      double d;  // the pair counts where the water particle is of this ghost's region
      if (nearest_feature(b, P.x[i], P.z[i], d) + 1 != region || d >= s_.reach) return;
      const double Fk = K.F(r2), Vi = P.m[i] / P.rho[i];
      // the ghost's pressure and viscous terms of m_i du_i/dt (rhs.hpp), with r = r_g - r_i
      const double fp = Vi * Vg * Fk * (P.p[g_i] + P.p[i]);
      const double ur = (P.u[g_i] - P.u[i]) * rx + (P.w[g_i] - P.w[i]) * rz;
      const double fv = Vi * Vg * Fk * viscous_pressure(prm, ur, r2, P.rho[i], P.rho[g_i]);
      const double fx = -(fp + fv) * rx, fz = -(fp + fv) * rz;  // on the body
      F.fx += fx;
      F.fz += fz;
      F.my += (zg - centroid_[b][1]) * fx - (xg - centroid_[b][0]) * fz;
    });
  }
  return out;
}

}  // namespace hywave::sph

#pragma once
// Plane geometry of the case's polygons (structures), for the case checks: the tests a
// polygon must pass before the SPH builds its ghosts (io/case_checks.cpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace hywave::io::polygon {

using Point = std::array<double, 2>;
using Polygon = std::vector<Point>;

inline double cross(const Point& a, const Point& b, const Point& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

inline int orientation(const Point& a, const Point& b, const Point& c) {
  const double v = cross(a, b, c);
  return (v > 0) - (v < 0);
}

// twice the signed area (> 0: counter-clockwise)
inline double area2(const Polygon& p) {
  double s = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point &a = p[k], &b = p[(k + 1) % p.size()];
    s += a[0] * b[1] - b[0] * a[1];
  }
  return s;
}

// the first point k whose next point (k + 1, cyclically) is within `tol` of it
inline std::optional<std::size_t> repeated_point(const Polygon& p, double tol) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point &a = p[k], &b = p[(k + 1) % p.size()];
    if (std::hypot(b[0] - a[0], b[1] - a[1]) <= tol) return k;
  }
  return std::nullopt;
}

inline bool on_segment(const Point& a, const Point& b, const Point& q) {
  return std::min(a[0], b[0]) <= q[0] && q[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= q[1] &&
         q[1] <= std::max(a[1], b[1]);
}

// whether segments ab and cd share a point (touching included)
inline bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
            o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
         (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b));
}

// the first two non-adjacent edges (k: from point k to k + 1) that meet, if any
inline std::optional<std::pair<std::size_t, std::size_t>> self_intersection(const Polygon& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // neighbours share a point
      if (segments_meet(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return std::make_pair(i, j);
    }
  return std::nullopt;
}

// the first point at which a counter-clockwise polygon turns clockwise (a reflex corner)
inline std::optional<std::size_t> reflex_point(const Polygon& p) {
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point &a = p[(k + n - 1) % n], &b = p[k], &c = p[(k + 1) % n];
    const double scale = std::hypot(b[0] - a[0], b[1] - a[1]) * std::hypot(c[0] - b[0], c[1] - b[1]);
    if (cross(a, b, c) < -1e-12 * scale) return k;
  }
  return std::nullopt;
}

// whether q lies strictly inside the polygon (crossing number)
inline bool contains(const Polygon& p, const Point& q) {
  bool in = false;
  const std::size_t n = p.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point &a = p[i], &b = p[j];
    if ((a[1] > q[1]) != (b[1] > q[1]) && q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0]) in = !in;
  }
  return in;
}

inline double point_segment_distance(const Point& q, const Point& a, const Point& b) {
  const double ex = b[0] - a[0], ez = b[1] - a[1], l2 = ex * ex + ez * ez;
  const double s = l2 > 0 ? std::clamp(((q[0] - a[0]) * ex + (q[1] - a[1]) * ez) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(q[0] - a[0] - s * ex, q[1] - a[1] - s * ez);
}

// The gap between two polygons: 0 when they overlap, touch or one holds the other
inline double distance(const Polygon& p, const Polygon& q) {
  const std::size_t n = p.size(), m = q.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j)
      if (segments_meet(p[i], p[(i + 1) % n], q[j], q[(j + 1) % m])) return 0.0;
  if (contains(p, q[0]) || contains(q, p[0])) return 0.0;
  double d = INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      d = std::min(d, point_segment_distance(p[i], q[j], q[(j + 1) % m]));
      d = std::min(d, point_segment_distance(q[j], p[i], p[(i + 1) % n]));
    }
  return d;
}

// The span of z over which the vertical line at x cuts the polygon ({+inf, -inf}: it misses)
inline std::array<double, 2> z_range_at(const Polygon& p, double x) {
  std::array<double, 2> r{INFINITY, -INFINITY};
  const std::size_t n = p.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point &a = p[k], &b = p[(k + 1) % n];
    if (x < std::min(a[0], b[0]) || x > std::max(a[0], b[0])) continue;
    if (a[0] == b[0]) {
      r[0] = std::min({r[0], a[1], b[1]}), r[1] = std::max({r[1], a[1], b[1]});
    } else {
      const double z = a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0]);
      r[0] = std::min(r[0], z), r[1] = std::max(r[1], z);
    }
  }
  return r;
}

}  // namespace hywave::io::polygon

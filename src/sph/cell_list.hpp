#pragma once
// Cell-linked list (cells of the kernel support size) over a set of points, built by a
// counting sort. Particles are sorted by cell once per step (Particles::permute with
// order()), so that neighbours are close in memory; queries then visit the 3 x 3 cells
// around a point. Deterministic: the visiting order depends only on positions.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hywave::sph {

class CellList {
 public:
  // cell: cell size (>= kernel support). The box grows to cover all points given.
  explicit CellList(double cell) : cell_(cell), inv_cell_(1.0 / cell) {}
  // Bins n points (x[i], z[i]) in cells at whole multiples of the cell size from x = z = 0,
  // so that a point falls in the same cell whatever other points are binned with it. With
  // `key` (the particles' ids) the points of a cell are in increasing key, so that every
  // neighbour sum visits the same particles in the same order whatever their indices are:
  // an SPH split over ranks (sph/decomposition.hpp) sums as one rank does. Without, in
  // increasing index.
  void build(const double* x, const double* z, std::size_t n, const std::int64_t* key = nullptr);
  // The permutation that sorts the points by cell (by key, or stable, within a cell).
  const std::vector<std::size_t>& order() const { return order_; }
  // Calls f(j) for every point j (index into the arrays given to build) whose cell is one
  // of the 3 x 3 around (px, pz); the caller tests the distance.
  template <class F>
  void for_each_near(double px, double pz, F&& f) const {
    const int ci = cell_x(px), cj = cell_z(pz);
    for (int dj = -1; dj <= 1; ++dj) {
      const int j = cj + dj;
      if (j < 0 || j >= nz_) continue;
      for (int di = -1; di <= 1; ++di) {
        const int i = ci + di;
        if (i < 0 || i >= nx_) continue;
        const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(order_[k]);
      }
    }
  }
  // Calls f(j) for every point j in the cells within `radius` of (px, pz) (a block of
  // (2 ceil(radius / cell) + 1)^2 cells; the caller tests the distance). For queries wider
  // than the cell size (a wider weight than the kernel's, e.g. an MLS reconstruction).
  template <class F>
  void for_each_within(double px, double pz, double radius, F&& f) const {
    const int r = std::max(1, static_cast<int>(std::ceil(radius * inv_cell_)));
    const int ci = cell_x(px), cj = cell_z(pz);
    for (int j = std::max(cj - r, 0); j <= std::min(cj + r, nz_ - 1); ++j)
      for (int i = std::max(ci - r, 0); i <= std::min(ci + r, nx_ - 1); ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(order_[k]);
      }
  }
  // The same 3 x 3 block as ranges: calls f(k0, k1) for each of its (up to) 3 rows, where
  // order()[k], k0 <= k < k1, are the points of the row's (up to) 3 adjacent cells
  // (contiguous in order(); after sorting the points by order() they are k itself).
  template <class F>
  void for_each_near_row(double px, double pz, F&& f) const {
    const int ci = cell_x(px), cj = cell_z(pz);
    const int i0 = std::max(ci - 1, 0), i1 = std::min(ci + 1, nx_ - 1);
    if (i0 > i1) return;
    for (int j = std::max(cj - 1, 0); j <= std::min(cj + 1, nz_ - 1); ++j) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_;
      f(start_[c + i0], start_[c + i1 + 1]);
    }
  }
  // Calls f(j) for every point j in the 3 columns of cells around x (all heights): the
  // points within one cell width of x horizontally, e.g. for the highest particle there.
  template <class F>
  void for_each_in_columns(double px, F&& f) const {
    for_each_in_columns(px, 0.0, std::forward<F>(f));  // reach 0: the 3 columns
  }
  // The same over the columns of cells within `reach` of x horizontally (at least the 3).
  template <class F>
  void for_each_in_columns(double px, double reach, F&& f) const {
    const int r = std::max(1, static_cast<int>(std::ceil(reach * inv_cell_)));
    const int ci = cell_x(px), i0 = std::max(ci - r, 0), i1 = std::min(ci + r, nx_ - 1);
    if (i0 > i1) return;
    for (int j = 0; j < nz_; ++j) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_;
      for (std::size_t k = start_[c + i0]; k < start_[c + i1 + 1]; ++k) f(order_[k]);
    }
  }
  double cell() const { return cell_; }
  // A stamp unique to each build (across all CellList objects of the process): users that
  // cache neighbour data keep the stamp they built it from and rebuild when it differs.
  std::uint64_t build_stamp() const { return stamp_; }
  int nx() const { return nx_; }
  int nz() const { return nz_; }

 private:
  // floor, not truncation: points left of / below the box map to negative cells (skipped)
  // (the global cell of a point is a function of the point alone: floor(x / cell))
  int cell_x(double x) const { return static_cast<int>(std::floor(x * inv_cell_) - ix0_); }
  int cell_z(double z) const { return static_cast<int>(std::floor(z * inv_cell_) - iz0_); }
  double cell_, inv_cell_;
  double ix0_ = 0.0, iz0_ = 0.0;  // the box's first cell, in whole cells from the origin
  int nx_ = 0, nz_ = 0;
  std::vector<std::size_t> start_;  // (nx*nz + 1) offsets into order_
  std::vector<std::size_t> order_;  // point indices sorted by cell
  std::vector<int> cell_of_;
  std::vector<std::size_t> fill_;  // the counting sort's next slot per cell
  std::uint64_t stamp_ = 0;  // 0: never built
};

}  // namespace hywave::sph

#include "sph/cell_list.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>

namespace hywave::sph {

void CellList::build(const double* x, const double* z, std::size_t n, const std::int64_t* key) {
  if (!(cell_ > 0.0)) throw std::invalid_argument("CellList: cell size must be > 0");
  // the only process-wide state of the SPH module: a counter that hands out build stamps
  static std::atomic<std::uint64_t> next_stamp{1};
  stamp_ = next_stamp.fetch_add(1, std::memory_order_relaxed);
  // The box covers all points; one cell row/column of slack is not needed because
  // for_each_near clips the 3 x 3 block to the box.
  double xmin = std::numeric_limits<double>::max(), xmax = -xmin;
  double zmin = xmin, zmax = -xmin;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, x[i]);
    xmax = std::max(xmax, x[i]);
    zmin = std::min(zmin, z[i]);
    zmax = std::max(zmax, z[i]);
  }
  if (n == 0) xmin = xmax = zmin = zmax = 0.0;
  ix0_ = std::floor(xmin * inv_cell_);
  iz0_ = std::floor(zmin * inv_cell_);
  const double span_x = std::floor(xmax * inv_cell_) - ix0_, span_z = std::floor(zmax * inv_cell_) - iz0_;
  // A NaN or a runaway particle would make the grid unbounded: refuse rather than allocate.
  if (!(span_x < 1e8) || !(span_z < 1e8) || span_x * span_z > 1e9)
    throw std::runtime_error("CellList: points span an unreasonable box (NaN or escaped particle)");
  nx_ = static_cast<int>(span_x) + 1;
  nz_ = static_cast<int>(span_z) + 1;
  const std::size_t ncell = static_cast<std::size_t>(nx_) * nz_;

  // Counting sort: count per cell, exclusive prefix sum, stable placement.
  cell_of_.resize(n);
  start_.assign(ncell + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int ci = std::min(cell_x(x[i]), nx_ - 1), cj = std::min(cell_z(z[i]), nz_ - 1);
    const int c = cj * nx_ + ci;
    cell_of_[i] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;
  if (!key) return;
  // a few points per cell: insertion sort by key
  for (std::size_t c = 0; c < ncell; ++c)
    for (std::size_t k = start_[c] + 1; k < start_[c + 1]; ++k) {
      const std::size_t v = order_[k];
      std::size_t m = k;
      for (; m > start_[c] && key[order_[m - 1]] > key[v]; --m) order_[m] = order_[m - 1];
      order_[m] = v;
    }
}

}  // namespace hywave::sph

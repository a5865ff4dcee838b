#pragma once
// The (x, y, sigma) grid of one 3D FNPF domain. The x and y lines are two fnpf::SigmaGrid
// (the 2D grid's stencils, halo rules and sigma levels), so that a field that does not
// vary in y is differentiated in x and sigma exactly as the 2D model does it.
// Fields are stored column by column, sigma fastest: column (i, j) has the index
// col(i, j) = (j + a) * cx + (i + a), with a halo of a = order/2 columns on every side,
// filled by mirror (walls: d/dn = 0, walls are symmetry lines) or wrap (periodic).
// Surface fields without halo are stored x fastest: index j * nx + i.
#include <vector>

#include "fnpf/sigma_grid.hpp"

namespace hywave::fnpf3d {

enum class Side { wall, periodic };

class Grid3 {
 public:
  Grid3(double x_min, double x_max, int nx, Side x_sides, double y_min, double y_max, int ny,
        Side y_sides, int nz, int order, bool clustered, double stretch);

  fnpf::SigmaGrid gx, gy;  // the x line (with the sigma levels and stencils) and the y line
  int nx, ny, nz, a;
  int cx, cy;              // columns per row and rows, halo included
  double dx, dy;
  const std::vector<double>& sigma() const { return gx.sigma; }
  const std::vector<fnpf::SigmaStencil>& sten() const { return gx.sten; }
  bool periodic_x() const { return gx.periodic; }
  bool periodic_y() const { return gy.periodic; }
  double x(int i) const { return gx.x(i); }
  double y(int j) const { return gy.x(j); }
  int col(int i, int j) const { return (j + a) * cx + i + a; }
  int columns() const { return cx * cy; }
  int surface_nodes() const { return nx * ny; }

  // Fills the halo of a cx*cy*width array (width values per column) from the interior,
  // rows first (x halo), then whole rows (y halo), so that the corners are filled too.
  void fill_halo(double* f, int width) const;
  // Copies a surface field (j*nx + i) into a halo-filled column array of width 1.
  void to_halo(const double* surface, std::vector<double>& halo) const;
  // Derivatives of a halo-filled width-1 array at the interior nodes (out: j*nx + i).
  void ddx(const double* f_halo, double* out, const std::vector<double>& w) const;
  void ddy(const double* f_halo, double* out, const std::vector<double>& w) const;
};

// to[k] = from[k], k < n: a column's few levels (a loop: a call to memmove per column
// costs more than the copy)
inline void copy_column(const double* __restrict from, double* __restrict to, int n) {
  for (int k = 0; k < n; ++k) to[k] = from[k];
}

// Interior index of the extended index q of a line of n nodes: wrap (periodic) or mirror
// about the end node (wall), as the halo.
int map_index(int q, int n, bool periodic);

}  // namespace hywave::fnpf3d

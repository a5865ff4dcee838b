#pragma once
// The (x, sigma) grid of one FNPF domain and its flexible-order stencils.
// Fields are stored column by column with sigma fastest (index c*nz + j) and a
// halo of `a` columns on each side, filled by mirror (walls: d/dx = 0) or wrap
// (periodic), so that every x-derivative uses the same centred stencil.
#include <vector>

namespace hywave::fnpf {

struct SigmaStencil {
  int start = 0;             // first level used
  std::vector<double> d1;    // d/dsigma weights over levels start..start+r-1
  std::vector<double> d2;    // d2/dsigma2 weights
};

class SigmaGrid {
 public:
  // order: FD order (even); nz levels from bed (sigma=0) to surface (sigma=1);
  // stretch > 0 clusters levels toward the surface (sigma = sin-mapping, see .cpp).
  SigmaGrid(double x_min, double x_max, int nx, int nz, bool periodic, int order,
            bool clustered, double stretch);

  int nx, nz, a, order;
  bool periodic;
  double x_min, dx;
  std::vector<double> sigma;          // nz levels, sigma[0] = 0, sigma[nz-1] = 1
  std::vector<SigmaStencil> sten;     // one per level
  std::vector<double> wx1, wx2;       // centred x weights, 2a+1 points
  int columns() const { return nx + 2 * a; }   // with halo
  double x(int i) const { return x_min + i * dx; }

  // Fills the halo columns of a (nx + 2a) x `width` column-major array (width values
  // per column, column c = i + a) from the interior, by mirror or wrap.
  void fill_halo(double* f, int width) const;
  // x-derivative of a halo-filled surface array (width 1) at interior points.
  void ddx(const double* f_halo, double* out, const std::vector<double>& w) const;
};

}  // namespace hywave::fnpf

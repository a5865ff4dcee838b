#pragma once
// Geometric multigrid V-cycle for the second-order (3-point) discretisation of the
// sigma-transformed Laplace operator, the preconditioner of the 3D FNPF's GMRES
// (Engsig-Karup et al. 2009, J. Comput. Phys. 228: the low-order operator about still
// water preconditions the high-order one; OceanWave3D solves it by multigrid).
//   - coarsening in x and y only (every level keeps all sigma levels: nz is small and the
//     vertical coupling, h/nz against dx, is the strong one);
//   - smoother: vertical-line Gauss-Seidel, red-black over the (i, j) columns, one
//     banded (bed row: 3 entries, then tridiagonal) solve per column;
//   - coarse operators rediscretised on the coarse nodes (the geometry injected), full
//     weighting restriction, (bi)linear prolongation, mirrored at walls, wrapped when
//     periodic; a direction stops coarsening when its node count does not halve, or when
//     it is already twice as coarse as the other (semi-coarsening toward isotropy);
//   - a sparse LU (Eigen SparseLU) on the coarsest level.
// Unknowns of one level: column (j*nx + i) times nz values, levels 0..nz-2 unknown, the
// surface level nz-1 kept zero (the homogeneous Dirichlet condition), so that the stencils
// need no branch at the top.
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <memory>
#include <vector>

#include "fnpf3d/grid3.hpp"

namespace hywave::fnpf3d {

// Geometry of the surface at each surface node (j*nx + i): total depth D = eta + h, the
// bed slopes and curvatures, and those of eta (zero: the linearised operator, D = h).
struct ColumnGeometry {
  std::vector<double> D, hx, hy, hxx, hyy, ex, ey, exx, eyy;
};

struct MultigridSettings {
  int pre_sweeps = 1, post_sweeps = 1;  // red-black line sweeps before/after the correction
  int coarsest_columns = 64;            // stop coarsening at or below this many columns
  // the plain cycle (from a zeroed iterate, the residual everywhere): the reference of the
  // fast one's two shortcuts (Multigrid::vcycle), for tests
  bool reference_cycle = false;
};

class Multigrid {
 public:
  Multigrid(const Grid3& g, const ColumnGeometry& geo, MultigridSettings s);

  // z = M^-1 r: one V-cycle from zero. r and z hold the unknowns ((j*nx+i)*(nz-1) + k).
  void precondition(const double* r, double* z);
  // y = A x with the level's second-order operator, both in the unknowns' layout
  // (exposed for tests, with matrix() the plain reference).
  void apply(int level, const double* x, double* y) const;
  // The level's operator assembled as a sparse matrix (the coarsest level's direct solve).
  Eigen::SparseMatrix<double> matrix(int level) const;
  int levels() const { return static_cast<int>(levels_.size()); }
  int level_nx(int l) const { return levels_[l].nx; }
  int level_ny(int l) const { return levels_[l].ny; }

 private:
  struct Level {
    int nx = 0, ny = 0;
    bool px = false, py = false;
    double dx = 0, dy = 0;
    int rx = 1, ry = 1;                 // coarsening factor to the next level
    std::vector<int> ie, iw, jn, js;    // neighbour indices (wrap or mirror)
    ColumnGeometry geo;
    // bed row per column: b0..b2 at levels 0..2, bx (E - W), by (N - S)
    std::vector<double> b0, b1, b2, bx, by;
    // interior rows per node (c*nz + k, k >= 1): centre column lo, di, up; x- and y-
    // cross-derivative factors ex = sigma_x/dx, ey = sigma_y/dy. Single precision: the
    // second-order operator about still water approximates the solved one far beyond
    // 1e-7 anyway, and the sweeps are bound by the memory traffic of these arrays.
    std::vector<float> lo, di, up, ex, ey;
    // the column solve: row-0 elimination factor and modified upper entry per column,
    // inverse pivots per node (double, so that the line solve is exact to round-off for
    // the stored operator; the multipliers are l_k = lo_k / piv_(k-1))
    std::vector<double> f, u0, inv_piv;
    std::vector<double> x, b, r;        // work, c*nz + k
    int columns() const { return nx * ny; }
  };

  // the red-black colouring holds: no periodic line of odd length
  static bool red_black(const Level& L);
  void build_level(Level& L) const;
  void factor_columns(Level& L) const;
  // y = A x (b null) or y = b - A x, in the level layout (stride nz); with colour_0_only,
  // at the columns of colour 0 ((i + j) even) alone
  void residual(const Level& L, const double* x, const double* b, double* y, bool colour_0_only = false) const;
  // one red-black sweep; zero_start: the iterate is zero (its colour-0 half needs no
  // neighbours, and x need not be cleared)
  void smooth(Level& L, bool zero_start = false) const;
  // B columns' line solves interleaved (independent recurrences hide each other's latency)
  template <int B>
  void solve_columns(const Level& L, const int* c, double* const* g) const;
  void relax_row(Level& L, int j, int colour, bool zero_start) const;
  // full weighting of fine.r; colour_0_only: fine.r is zero at the colour-1 columns
  void restrict_to(const Level& fine, Level& coarse, bool colour_0_only) const;
  void prolong_add(const Level& coarse, Level& fine) const;
  void vcycle(int l);
  void coarsest_solve(Level& L);

  int nz_, nzu_;
  MultigridSettings s_;
  std::vector<double> sigma_;
  std::vector<double> c1_, c2_;  // 3-point sigma weights at level k (nodes k-1..k+1), k >= 1
  double c1b_[3];                // one-sided d/dsigma at the bed (nodes 0..2)
  std::vector<Level> levels_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  Eigen::VectorXd coarse_b_, coarse_x_;
};

}  // namespace hywave::fnpf3d

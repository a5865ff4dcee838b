#pragma once
// The sigma-transformed Laplace problem of one 3D FNPF domain (docs/design.md §2, P10-P12):
//   Phi_xx + Phi_yy + 2 sigma_x Phi_xs + 2 sigma_y Phi_ys
//     + (sigma_x^2 + sigma_y^2 + sigma_z^2) Phi_ss + (sigma_xx + sigma_yy) Phi_s = 0,
//   Phi = phi_s at sigma = 1,
//   (sigma_z + h_x sigma_x + h_y sigma_y) Phi_s + h_x Phi_x + h_y Phi_y = 0 at sigma = 0,
// walls: symmetry lines (mirrored halo, Phi_n = 0 discretely), as the 2D model's x walls.
// The flexible-order operator is applied matrix-free with the 2D model's x and sigma
// stencils (and the x stencils in y), solved by GMRES right-preconditioned with one
// multigrid V-cycle on the second-order operator about still water (fnpf3d/multigrid.hpp).
#include <memory>
#include <vector>

#include "core/archive.hpp"
#include "fnpf/gmres.hpp"
#include "fnpf/laplace.hpp"
#include "fnpf3d/grid3.hpp"
#include "fnpf3d/krylov.hpp"
#include "fnpf3d/multigrid.hpp"

namespace hywave::fnpf3d {

// Bed depth and its derivatives at the surface nodes (j*nx + i).
struct Bed {
  std::vector<double> h, hx, hy, hxx, hyy;
};

class Laplace3 {
 public:
  Laplace3(const Grid3& grid, Bed bed, fnpf::SolverSettings settings, MultigridSettings mg);

  // Sets the free surface eta (nx*ny values): the geometry coefficients of the operator.
  void set_surface(const double* eta);
  // Solves for Phi with Phi = phi_s at the surface. Phi (columns()*nz, halo included) holds
  // the initial guess on entry, the solution with halo filled on exit. False if GMRES did
  // not converge even with the multigrid rebuilt about the current surface.
  bool solve(const double* phi_s, std::vector<double>& Phi);
  // Vertical velocity at the surface, w = sigma_z Phi_s at sigma = 1 (nx*ny values).
  void surface_w(const std::vector<double>& Phi, double* w) const;
  // Nodal u = Phi_x + sigma_x Phi_s, v = Phi_y + sigma_y Phi_s, w = sigma_z Phi_s
  // (index (j*nx + i)*nz + k).
  void velocities(const std::vector<double>& Phi, std::vector<double>& u, std::vector<double>& v,
                  std::vector<double>& w) const;
  // The discrete operator applied to a full field (halo layout, top level included), at
  // the unknown rows ((j*nx + i)*(nz-1) + k); for tests.
  void apply_full(const std::vector<double>& F, std::vector<double>& y) const;

  const fnpf::SolveStats& stats() const { return stats_; }
  int last_iterations() const { return last_iterations_; }
  double last_residual() const { return last_residual_; }
  int unknowns() const { return n_; }
  const Grid3& grid() const { return g_; }
  const Multigrid& preconditioner() const { return *mg_; }
  const std::vector<double>& eta_x() const { return eta_x_; }
  const std::vector<double>& eta_y() const { return eta_y_; }
  const std::vector<double>& depth_total() const { return D_; }  // D = eta + h
  // Checkpoint: the last surface and the one the multigrid was rebuilt on (none: still water).
  void serialize(Archive& a);

 private:
  void apply(const double* x, const double* top, double* y) const;  // rows of the unknowns
  // F_ from the unknowns x and the surface values top, Fs_ = dF/dsigma below the surface,
  // both with the halo filled
  void load_columns(const double* x, const double* top) const;
  void apply_column(int i, int j, double* pad, double* y) const;  // one column's rows
  void build_preconditioner(const std::vector<double>* eta);         // null: linearised
  // out[v] = sigma derivative of the column at levels k0 + v, v < V (W: w1_ or w2_, chunk
  // number m), from a zero-padded copy of the column (col points at its level 0)
  void sigma_chunk(const std::vector<double>& W, const std::vector<int>& t_range, int m, const double* col,
                   int k0, double* out) const;
  // col -> pad + r_ - 1 (pad: pad_length_ values, zero outside the column)
  void copy_padded(const double* col, double* pad) const;

  const Grid3& g_;
  Bed bed_;
  fnpf::SolverSettings s_;
  MultigridSettings mg_settings_;
  int n_, nzu_;
  // geometry of the current surface, per surface node. The metric terms at level sigma
  // are linear and quadratic in sigma with per-column factors, formed where used:
  //   sigma_x = ax - sigma bx,  ax = h_x/D, bx = (h_x + eta_x)/D  (sigma_y: ay, by)
  //   sigma_xx + sigma_yy = c0 - sigma c1 - 2 (sigma_x bx + sigma_y by),
  //   c0 = (h_xx + h_yy)/D, c1 = (h_xx + h_yy + eta_xx + eta_yy)/D
  std::vector<double> D_, inv_D_, eta_x_, eta_y_, eta_xx_, eta_yy_;
  std::vector<double> ax_, bx_, ay_, by_, c0_, c1_;
  std::vector<double> sigma_pad_;  // the sigma levels, V zeros past the surface
  // The sigma stencils by offset t = q - k + (r - 1) from the level k (r points, at most
  // r - 1 either side): W[t * nzp_ + k], zero outside the stencil, so that V consecutive
  // levels are summed as V-wide vectors (d/dsigma at levels 0..nz-2, d2/dsigma2 at 1..nz-2).
  // A chunk m sums only the offsets t in [t_range[2m], t_range[2m+1]) where one of its
  // levels has a weight (t1_ for w1_ with chunks from level 0, t2_ for w2_ from level 1).
  static constexpr int V = 4;
  int r_ = 0, nzp_ = 0, pad_length_ = 0;
  std::vector<double> w1_, w2_;
  std::vector<int> t1_, t2_;
  mutable std::vector<double> F_, Fs_;
  std::vector<double> zeros_top_, b_, x_;
  std::unique_ptr<ParallelGmres> gmres_;
  std::unique_ptr<Multigrid> mg_;
  fnpf::SolveStats stats_;
  int last_iterations_ = 0;
  double last_residual_ = 0.0;
  std::vector<double> surface_, pre_eta_;
};

}  // namespace hywave::fnpf3d

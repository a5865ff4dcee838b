#pragma once
// The sigma-transformed Laplace problem of one FNPF domain (docs/design.md §2, 2D form of P10-P12):
//   Phi_xx + 2 sigma_x Phi_xs + (sigma_x^2 + sigma_z^2) Phi_ss + sigma_xx Phi_s = 0, 0 < sigma < 1
//   Phi = phi_s at sigma = 1;  (sigma_z + h_x sigma_x) Phi_s + h_x Phi_x = 0 at sigma = 0.
// Applied matrix-free with the flexible-order stencils of SigmaGrid, solved by GMRES
// right-preconditioned with a sparse LU of the second-order discretisation of the
// linearised (eta = 0) operator, factorised once (Engsig-Karup et al. 2009).
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <memory>
#include <vector>

#include "core/archive.hpp"
#include "fnpf/banded_lu.hpp"
#include "fnpf/gmres.hpp"
#include "fnpf/sigma_grid.hpp"

namespace hywave::fnpf {

struct SolverSettings {
  double tolerance = 1e-8;
  int max_iterations = 50;
  int restart = 20;
};

struct SolveStats {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;
  int refactorisations = 0;
  bool banded_preconditioner = false;
};

class LaplaceSolver {
 public:
  // h, h_x, h_xx: still-water depth and its derivatives at the nx nodes.
  LaplaceSolver(const SigmaGrid& grid, std::vector<double> h, std::vector<double> h_x,
                std::vector<double> h_xx, SolverSettings settings);

  // Sets the free surface eta (nx values): geometry coefficients of the operator.
  void set_surface(const double* eta);
  // Solves for Phi with Phi = phi_s at the surface. Phi (columns*nz, halo included) holds
  // the initial guess on entry; on exit the solution with halo filled. Returns false if
  // GMRES failed even after refactorising the preconditioner about the current surface.
  bool solve(const double* phi_s, std::vector<double>& Phi);
  // Vertical velocity at the surface, w = sigma_z Phi_s at sigma = 1 (nx values).
  void surface_w(const std::vector<double>& Phi, double* w) const;
  // Nodal u = Phi_x + sigma_x Phi_s and w = sigma_z Phi_s at all nx*nz nodes (index i*nz+j).
  void velocities(const std::vector<double>& Phi, std::vector<double>& u,
                  std::vector<double>& w) const;
  // Applies the discrete operator to the full field (top row included), at interior
  // unknown rows; exposed for tests (residual of a known solution).
  void apply_full(const std::vector<double>& F, std::vector<double>& y) const;

  const SolveStats& stats() const { return stats_; }
  int unknowns() const { return n_; }
  const SigmaGrid& grid() const { return g_; }
  const std::vector<double>& depth_total() const { return D_; }  // D = eta + h
  const std::vector<double>& eta_x() const { return eta_x_; }
  // Checkpoint: the last surface set and the one the preconditioner was factorised on
  // (none: the linearised still-water operator); loading rebuilds both from them.
  void serialize(Archive& a);

 private:
  void factorise_preconditioner(bool linearised);
  void apply(const double* x, const double* top, double* y) const;  // rows of the unknowns

  const SigmaGrid& g_;
  std::vector<double> h_, hx_, hxx_;
  SolverSettings s_;
  int n_;           // unknowns: nx * (nz-1)
  int nzu_;         // unknown levels per column: nz-1
  // geometry of the current surface, per node i*nz + j
  std::vector<double> D_, eta_x_, sig_x_, sig_xx_;
  // work arrays
  mutable std::vector<double> F_, Fs_;
  std::vector<double> zeros_top_, b_, x_;
  std::unique_ptr<Gmres> gmres_;
  // preconditioner: banded LU when the operator is banded (walls), else pivoting sparse LU
  BandedLU band_lu_;
  bool use_band_ = false;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  SolveStats stats_;
  std::vector<double> surface_;  // the eta of the last set_surface
  std::vector<double> pre_eta_;  // the eta the preconditioner was factorised on (empty: linearised)
};

}  // namespace hywave::fnpf

#pragma once
// One FNPF domain: the free-surface state (eta, phi_s), its Laplace solver, relaxation
// zones, RK4 time stepping (P6, P7 in 2D) and kinematics at arbitrary points (P33-P36).
#include <memory>
#include <string>
#include <vector>

#include "fnpf/laplace.hpp"
#include "fnpf/relaxation.hpp"
#include "fnpf/sigma_grid.hpp"

namespace hywave::fnpf {

struct TankConfig {
  double x_min = 0.0, x_max = 1.0;
  int nx = 0, nz = 0;
  bool periodic = false;
  int order = 6;
  bool clustered = false;
  double stretch = 1.5;
  double gravity = 9.81;
  SolverSettings solver;
  // Savitzky-Golay filter of eta and phi_s every `filter_every` steps (0: off)
  int filter_every = 0, filter_half_width = 6, filter_order = 4;
};

struct TankStats {
  long steps = 0;
  double wall_solve = 0.0;  // seconds in the Laplace solves
};

class Tank {
 public:
  // depth(x): still-water depth h(x) > 0, sampled at the nodes (then smoothed over
  // `bed_smoothing` metres, Gaussian; 0 disables) and differentiated with the FD stencils.
  Tank(const TankConfig& cfg, const std::function<double(double)>& depth, double bed_smoothing);

  void add_zone(RelaxationZone zone);
  // Coupling zone `zone` (index in zones()): the SPH surface data at its nodes (P32);
  // w_s empty: the FNPF's own w~ in the kinematic condition; phi_s empty: phi_s is not
  // relaxed (fnpf/relaxation.hpp).
  void set_feedback(std::size_t zone, const std::vector<double>& eta_s,
                    const std::vector<double>& w_s, const std::vector<double>& phi_s = {});
  // Initial surface state; Phi is solved from it.
  void set_state(const std::vector<double>& eta, const std::vector<double>& phi_s);

  // One RK4 step from t to t + dt, then the relaxation zones at t + dt.
  // Throws UnstableError (NaN, dry column, solver failure).
  void step(double t, double dt);

  // The kinematics of one state, kept by the coupler to interpolate in time between
  // FNPF steps: eta and the nodal velocities (index i*nz + j).
  struct Kinematics {
    double t = 0.0;
    std::vector<double> eta, u, w;
    void serialize(Archive& a) { a(t), a(eta), a(u), a(w); }
  };
  // (solves the present state's Laplace problem if it is not yet: non-const, like every
  // query of the present kinematics below)
  Kinematics kinematics(double t);

  // Surface elevation at x (5-point Lagrange interpolation of the nodal eta).
  double eta_at(double x) const { return eta_at(x, eta_); }
  double eta_at(double x, const std::vector<double>& eta) const;
  // Velocity (u, w) at (x, z) to fourth order: tensor Lagrange interpolation of nodal
  // velocities on the 5 x 5 nodes around the point (= the paper's Taylor series (P33) with
  // 2a + 1 = 5 terms per direction built from the 5-point stencils). Above the computed
  // surface the surface value is used (sigma clamped to 1), as the paper does.
  void velocity_at(double x, double z, double& u, double& w);
  // The same for a kept state
  void velocity_at(double x, double z, const Kinematics& k, double& u, double& w) const;

  bool contains(double x) const { return x >= cfg_.x_min - 1e-12 && x <= cfg_.x_max + 1e-12; }
  const SigmaGrid& grid() const { return grid_; }
  const std::vector<double>& eta() const { return eta_; }
  const std::vector<double>& phi_s() const { return phi_s_; }
  // Phi of the present state, with halo, (i + a)*nz + j (one GMRES solve when the state
  // changed since the last; the run's next step starts from it either way)
  const std::vector<double>& Phi() {
    solve_present();
    return Phi_;
  }
  const std::vector<double>& depth() const { return h_; }
  // Checkpoint: the state, the solver's guesses and caches, the coupling zones' feedback
  // and the ledger, so that a resumed run takes the same steps
  void serialize(Archive& a);
  // Nodal velocities of the current state (computed on demand, cached).
  const std::vector<double>& nodal_u();
  const std::vector<double>& nodal_w();
  // Water volume per unit width, integral of (eta + h) dx (trapezoidal; periodic: sum).
  double volume() const;
  // Volume added by the relaxation zones so far (the ledger's inflow; coupling zones: their
  // eta relaxation and the flux of their w~ blend).
  double relaxation_inflow() const { return relax_inflow_; }
  const SolveStats& solver_stats() const { return solver_->stats(); }
  const TankConfig& config() const { return cfg_; }
  const std::vector<RelaxationZone>& zones() const { return zones_; }

 private:
  // Right-hand side of (P6, P7) for the state (eta, phi_s); uses and updates Phi_.
  // stage: RK4 stage 0 (the present state: solve_present), 1..3 (selects the
  // initial-guess history), or -1 (no history).
  void rhs(const std::vector<double>& eta, const std::vector<double>& phi_s, double t,
           std::vector<double>& deta, std::vector<double>& dphi, int stage);
  void relax(double t, double dt);
  void filter();
  void check_state(double t) const;
  void stencil5(double x, int& i0, double w[5]) const;  // 5-point Lagrange in x
  // Phi of the present (eta, phi_s), solved when the last solve was of another state (the
  // last RK stage): the kinematics are those of the state, and the next step's first stage
  // reuses the solve.
  void solve_present();
  void sample_velocity(double x, double z, const double* eta, const double* U, const double* W,
                       double& u, double& w) const;

  TankConfig cfg_;
  SigmaGrid grid_;
  std::vector<double> h_, hx_, hxx_;
  std::unique_ptr<LaplaceSolver> solver_;
  std::vector<double> eta_, phi_s_;
  std::vector<double> Phi_;
  bool phi_present_ = false;  // Phi_ is the solution for (eta_, phi_s_)
  std::vector<RelaxationZone> zones_;
  // RK4 work
  std::vector<double> k_eta_[4], k_phi_[4], e_tmp_, p_tmp_, w_s_, ex_, px_, halo_;
  std::vector<double> sg_weights_;
  std::vector<double> sigma_inv_den_;  // 1 / prod (sigma_m - sigma_q) per window start j0
  // Phi of RK4 stages 1-3 at the last two steps: the initial guess of a stage is their
  // linear extrapolation in time, which roughly halves the GMRES iterations per solve
  // (stage 0 starts from the last stage's Phi).
  std::vector<double> phi_prev_[4], phi_prev2_[4];
  int history_ = 0;
  std::vector<double> u_nodes_, w_nodes_;
  bool kin_valid_ = false;
  double relax_inflow_ = 0.0;
  double t_ = 0.0;           // time of the present state (for messages)
  double blend_flux_ = 0.0;  // volume flux of the coupling zones' w~ blend in the last rhs()
  long steps_ = 0;
};

}  // namespace hywave::fnpf

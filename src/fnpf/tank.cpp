#include "fnpf/tank.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "fnpf/stencils.hpp"

namespace hywave::fnpf {

namespace {
// Node index of column q extended past the ends: wrap (periodic) or mirror about the
// wall node (walls are symmetry lines), as SigmaGrid's halo.
int map_index(int q, int nx, bool periodic) {
  if (periodic) return ((q % nx) + nx) % nx;
  if (q < 0) return -q;
  if (q > nx - 1) return 2 * (nx - 1) - q;
  return q;
}

// Savitzky-Golay smoothing weights: value at the centre of the least-squares polynomial
// of degree p through 2m+1 equally spaced points.
std::vector<double> savitzky_golay(int m, int p) {
  const int n = 2 * m + 1;
  Eigen::MatrixXd A(n, p + 1);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k <= p; ++k) A(i, k) = std::pow(static_cast<double>(i - m), k);
  Eigen::MatrixXd P = (A.transpose() * A).ldlt().solve(A.transpose());
  std::vector<double> w(n);
  for (int i = 0; i < n; ++i) w[i] = P(0, i);
  return w;
}
}  // namespace

Tank::Tank(const TankConfig& cfg, const std::function<double(double)>& depth, double bed_smoothing)
    : cfg_(cfg),
      grid_(cfg.x_min, cfg.x_max, cfg.nx, cfg.nz, cfg.periodic, cfg.order, cfg.clustered,
            cfg.stretch) {
  const int nx = grid_.nx, a = grid_.a, cols = grid_.columns();
  // Bed: sample, smooth (Gaussian of standard deviation bed_smoothing, mirrored at walls),
  // then differentiate with the same stencils as the solution, so that h_x, h_xx are smooth.
  std::vector<double> raw(nx);
  for (int i = 0; i < nx; ++i) raw[i] = depth(grid_.x(i));
  h_ = raw;
  if (bed_smoothing > 0) {
    const int half = static_cast<int>(std::ceil(3.0 * bed_smoothing / grid_.dx));
    for (int i = 0; i < nx; ++i) {
      double s = 0.0, ws = 0.0;
      for (int k = -half; k <= half; ++k) {
        const int q = std::clamp(map_index(i + k, nx, cfg.periodic), 0, nx - 1);
        const double d = k * grid_.dx / bed_smoothing;
        const double wk = std::exp(-0.5 * d * d);
        s += wk * raw[q];
        ws += wk;
      }
      h_[i] = s / ws;
    }
  }
  for (int i = 0; i < nx; ++i)
    if (!(h_[i] > 0.0))
      throw ParameterError("depth", fmt::format("still-water depth is {} m at x = {} m; the FNPF "
                                                "needs a wet bed (h > 0) everywhere in its domain",
                                                h_[i], grid_.x(i)));
  std::vector<double> hh(cols);
  for (int i = 0; i < nx; ++i) hh[i + a] = h_[i];
  grid_.fill_halo(hh.data(), 1);
  hx_.resize(nx);
  hxx_.resize(nx);
  grid_.ddx(hh.data(), hx_.data(), grid_.wx1);
  grid_.ddx(hh.data(), hxx_.data(), grid_.wx2);
  solver_ = std::make_unique<LaplaceSolver>(grid_, h_, hx_, hxx_, cfg.solver);
  eta_.assign(nx, 0.0);
  phi_s_.assign(nx, 0.0);
  Phi_.assign(cols * grid_.nz, 0.0);
  for (auto& k : k_eta_) k.assign(nx, 0.0);
  for (auto& k : k_phi_) k.assign(nx, 0.0);
  e_tmp_.assign(nx, 0.0);
  p_tmp_.assign(nx, 0.0);
  w_s_.assign(nx, 0.0);
  ex_.assign(nx, 0.0);
  px_.assign(nx, 0.0);
  halo_.assign(cols, 0.0);
  if (cfg.filter_every > 0) sg_weights_ = savitzky_golay(cfg.filter_half_width, cfg.filter_order);
  // Lagrange denominators of the (up to) 5 sigma levels from each j0, for velocity_at
  const int r = std::min(5, grid_.nz);
  sigma_inv_den_.assign(static_cast<std::size_t>(grid_.nz) * 5, 0.0);
  for (int j0 = 0; j0 + r <= grid_.nz; ++j0)
    for (int m = 0; m < r; ++m) {
      double den = 1.0;
      for (int q = 0; q < r; ++q)
        if (q != m) den *= grid_.sigma[j0 + m] - grid_.sigma[j0 + q];
      sigma_inv_den_[static_cast<std::size_t>(j0) * 5 + m] = 1.0 / den;
    }
}

void Tank::serialize(Archive& a) {
  a.section("fnpf.tank");
  a.expect(static_cast<std::int64_t>(grid_.nx), "an FNPF domain's nx");
  a.expect(static_cast<std::uint64_t>(zones_.size()), "an FNPF domain's relaxation zones");
  a(eta_), a(phi_s_), a(Phi_), a(phi_present_);
  for (int s = 0; s < 4; ++s) a(phi_prev_[s]), a(phi_prev2_[s]);
  a(history_), a(u_nodes_), a(w_nodes_), a(kin_valid_);
  a(relax_inflow_), a(t_), a(blend_flux_), a(steps_);
  for (RelaxationZone& z : zones_) a(z.eta_feedback), a(z.w_feedback), a(z.phi_feedback), a(z.has_feedback);
  a(*solver_);
  if (a.loading() && (static_cast<int>(eta_.size()) != grid_.nx || phi_s_.size() != eta_.size()))
    throw ArchiveError("checkpoint: an FNPF state has the wrong node count");
}

void Tank::add_zone(RelaxationZone z) {
  z.nodes.clear();
  z.gamma.clear();
  const double width = z.x_max - z.x_min;
  for (int i = 0; i < grid_.nx; ++i) {
    const double x = grid_.x(i);
    if (x < z.x_min - 1e-12 || x > z.x_max + 1e-12) continue;
    const double chi = z.interior_at_max ? (z.x_max - x) / width : (x - z.x_min) / width;
    z.nodes.push_back(i);
    z.gamma.push_back(z.weight ? z.weight(x) : relaxation_weight(chi, z.beta));
  }
  z.has_feedback = false;
  zones_.push_back(std::move(z));
}

void Tank::set_feedback(std::size_t zone, const std::vector<double>& eta_s,
                        const std::vector<double>& w_s, const std::vector<double>& phi_s) {
  RelaxationZone& z = zones_.at(zone);
  if (z.kind != ZoneKind::coupling || eta_s.size() != z.nodes.size() ||
      (!w_s.empty() && w_s.size() != z.nodes.size()) ||
      (!phi_s.empty() && phi_s.size() != z.nodes.size()))
    throw std::invalid_argument("Tank::set_feedback: not a coupling zone, or wrong node count");
  z.eta_feedback = eta_s;
  z.w_feedback = w_s;
  z.phi_feedback = phi_s;
  z.has_feedback = true;
}

void Tank::set_state(const std::vector<double>& eta, const std::vector<double>& phi_s) {
  eta_ = eta;
  history_ = 0;  // a new state: no time history for the initial guesses
  phi_s_ = phi_s;
  solver_->set_surface(eta_.data());
  if (!solver_->solve(phi_s_.data(), Phi_))
    throw UnstableError("the Laplace solver did not converge on the initial state", 0.0,
                        fmt::format("FNPF domain [{}, {}] m", cfg_.x_min, cfg_.x_max),
                        "check the initial wave (steepness) or raise fnpf.solver.max_iterations");
  phi_present_ = true;
  kin_valid_ = false;
}

void Tank::solve_present() {
  if (phi_present_) return;
  solver_->set_surface(eta_.data());
  if (!solver_->solve(phi_s_.data(), Phi_))  // from the last stage's Phi: a close guess
    throw UnstableError("the Laplace solver (GMRES) did not converge on the updated state", t_,
                        fmt::format("FNPF domain [{}, {}] m", cfg_.x_min, cfg_.x_max),
                        "a smaller time step, fnpf.filter (Savitzky-Golay), or a finer grid");
  phi_present_ = true;
}

void Tank::rhs(const std::vector<double>& eta, const std::vector<double>& phi_s, double t,
               std::vector<double>& deta, std::vector<double>& dphi, int stage) {
  const int nx = grid_.nx, a = grid_.a;
  solver_->set_surface(eta.data());
  // The first stage's state is the present one. Its Phi is the present solve, from the last
  // stage's Phi as the guess (solve_present): the same whether an output (fields, probes,
  // the coupling's record) has solved it already or not, so that outputs never change the
  // run (a resumed run writes other outputs at its first step).
  const bool solved = stage == 0 && phi_present_;
  if (stage > 0 && history_ >= 1) {
    const auto& p1 = phi_prev_[stage];
    if (history_ >= 2) {
      const auto& p2 = phi_prev2_[stage];
      for (std::size_t q = 0; q < Phi_.size(); ++q) Phi_[q] = 2.0 * p1[q] - p2[q];
    } else {
      Phi_ = p1;
    }
  }
  if (!solved && !solver_->solve(phi_s.data(), Phi_)) {
    double emax = 0.0;
    int imax = 0;
    for (int i = 0; i < nx; ++i)
      if (std::abs(eta[i]) > emax) emax = std::abs(eta[i]), imax = i;
    throw UnstableError("the Laplace solver (GMRES) did not converge", t,
                        fmt::format("FNPF domain [{}, {}] m, largest |eta| = {:.4g} m at x = {:.3f} m",
                                    cfg_.x_min, cfg_.x_max, emax, grid_.x(imax)),
                        "a smaller time step, fnpf.filter (Savitzky-Golay), or a finer grid; the "
                        "wave may be breaking, which the potential-flow model cannot represent");
  }
  if (stage == 0) phi_present_ = true;
  if (stage > 0) {
    std::swap(phi_prev2_[stage], phi_prev_[stage]);
    phi_prev_[stage] = Phi_;
  }
  solver_->surface_w(Phi_, w_s_.data());
  ex_ = solver_->eta_x();
  for (int i = 0; i < nx; ++i) halo_[i + a] = phi_s[i];
  grid_.fill_halo(halo_.data(), 1);
  grid_.ddx(halo_.data(), px_.data(), grid_.wx1);
  // coupling zones: w~ <- gamma w~ + (1 - gamma) w~^S (P21, P32); the volume flux this
  // adds through (P6) goes on the ledger (step())
  blend_flux_ = 0.0;
  for (const RelaxationZone& z : zones_) {
    if (z.kind != ZoneKind::coupling || !z.has_feedback || z.w_feedback.empty()) continue;
    for (std::size_t n = 0; n < z.nodes.size(); ++n) {
      const int i = z.nodes[n];
      const double w_new = z.gamma[n] * w_s_[i] + (1.0 - z.gamma[n]) * z.w_feedback[n];
      double wgt = grid_.dx;
      if (!cfg_.periodic && (i == 0 || i == nx - 1)) wgt *= 0.5;
      blend_flux_ += wgt * (w_new - w_s_[i]) * (1.0 + ex_[i] * ex_[i]);
      w_s_[i] = w_new;
    }
  }
  const double g = cfg_.gravity;
  for (int i = 0; i < nx; ++i) {
    const double ex = ex_[i], w = w_s_[i], px = px_[i], s = 1.0 + ex * ex;
    deta[i] = -ex * px + w * s;                              // (P6), 2D
    dphi[i] = -g * eta[i] - 0.5 * px * px + 0.5 * w * w * s;  // (P7), 2D
  }
}

void Tank::step(double t, double dt) {
  const int nx = grid_.nx;
  // classical RK4
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0}, b[4] = {1.0, 2.0, 2.0, 1.0};
  for (int s = 0; s < 4; ++s) {
    if (s == 0) {
      rhs(eta_, phi_s_, t, k_eta_[0], k_phi_[0], 0);
      relax_inflow_ += dt / 6.0 * b[0] * blend_flux_;
      continue;
    }
    const double f = c[s] * dt;
    for (int i = 0; i < nx; ++i) {
      e_tmp_[i] = eta_[i] + f * k_eta_[s - 1][i];
      p_tmp_[i] = phi_s_[i] + f * k_phi_[s - 1][i];
    }
    rhs(e_tmp_, p_tmp_, t + f, k_eta_[s], k_phi_[s], s);
    relax_inflow_ += dt / 6.0 * b[s] * blend_flux_;
  }
  for (int i = 0; i < nx; ++i) {
    eta_[i] += dt / 6.0 * (k_eta_[0][i] + 2 * k_eta_[1][i] + 2 * k_eta_[2][i] + k_eta_[3][i]);
    phi_s_[i] += dt / 6.0 * (k_phi_[0][i] + 2 * k_phi_[1][i] + 2 * k_phi_[2][i] + k_phi_[3][i]);
  }
  ++steps_;
  phi_present_ = false;
  history_ = std::min(history_ + 1, 2);
  if (cfg_.filter_every > 0 && steps_ % cfg_.filter_every == 0) filter();
  t_ = t + dt;
  relax(t + dt, dt);
  check_state(t + dt);
  kin_valid_ = false;
}

void Tank::relax(double t, double dt) {
  for (const RelaxationZone& z : zones_) {
    // tau > 0: the zone is a relaxation at the rate (1 - gamma)/tau, integrated exactly over
    // the step, so its effect does not depend on dt; tau = 0: gamma once per step.
    const double rate_dt = z.tau > 0 ? dt / z.tau : 0.0;
    const bool coupling = z.kind == ZoneKind::coupling;
    if (coupling && !z.has_feedback) continue;
    const bool relax_phi = !coupling || !z.phi_feedback.empty();
    double phi_offset = 0.0;  // c of the coupling zone's phi~^S + c (relaxation.hpp)
    if (coupling && relax_phi) {
      double s = 0.0, sg = 0.0;
      for (std::size_t n = 0; n < z.nodes.size(); ++n) {
        s += z.gamma[n] * (phi_s_[z.nodes[n]] - z.phi_feedback[n]);
        sg += z.gamma[n];
      }
      if (sg > 0.0) phi_offset = s / sg;
    }
    for (std::size_t n = 0; n < z.nodes.size(); ++n) {
      const int i = z.nodes[n];
      double eta_t = 0.0, phi_t = 0.0;
      if (coupling) {
        eta_t = z.eta_feedback[n];
        if (relax_phi) phi_t = z.phi_feedback[n] + phi_offset;
      } else if (z.target) {
        z.target(grid_.x(i), t, eta_t, phi_t);
      }
      const double gm = z.tau > 0 ? std::exp(-(1.0 - z.gamma[n]) * rate_dt) : z.gamma[n];
      const double new_eta = gm * eta_[i] + (1.0 - gm) * eta_t;
      // volume ledger: what the zone adds (trapezoid weights as in volume())
      double wgt = grid_.dx;
      if (!cfg_.periodic && (i == 0 || i == grid_.nx - 1)) wgt *= 0.5;
      relax_inflow_ += (new_eta - eta_[i]) * wgt;
      eta_[i] = new_eta;
      if (relax_phi) phi_s_[i] = gm * phi_s_[i] + (1.0 - gm) * phi_t;
    }
  }
}

void Tank::filter() {
  const int nx = grid_.nx, m = cfg_.filter_half_width;
  phi_present_ = false;
  for (std::vector<double>* f : {&eta_, &phi_s_}) {
    std::vector<double> src = *f;
    for (int i = 0; i < nx; ++i) {
      double s = 0.0;
      for (int k = -m; k <= m; ++k) {
        s += sg_weights_[k + m] * src[std::clamp(map_index(i + k, nx, cfg_.periodic), 0, nx - 1)];
      }
      (*f)[i] = s;
    }
  }
}

void Tank::check_state(double t) const {
  for (int i = 0; i < grid_.nx; ++i) {
    if (!std::isfinite(eta_[i]) || !std::isfinite(phi_s_[i]))
      throw UnstableError("the free surface became NaN/inf", t,
                          fmt::format("FNPF x = {:.3f} m", grid_.x(i)),
                          "a smaller time step (time.dt or fnpf.courant), or fnpf.filter");
    if (eta_[i] + h_[i] <= 0.05 * h_[i])
      throw UnstableError("the water column ran dry", t,
                          fmt::format("FNPF x = {:.3f} m (eta = {:.4g} m, h = {:.4g} m)",
                                      grid_.x(i), eta_[i], h_[i]),
                          "the wave is too high for this depth (it would break); lower the wave "
                          "height or use SPH in that region");
  }
}

void Tank::stencil5(double x, int& i0, double w[5]) const {
  // nodes i0..i0+4 around x (indices may fall outside; the caller maps them); Lagrange
  // weights in the node-index coordinate s
  // on unit-spaced nodes the denominators prod_{m != k} (k - m) are 24, -6, 4, -6, 24
  static constexpr double inv_den[5] = {1.0 / 24, -1.0 / 6, 1.0 / 4, -1.0 / 6, 1.0 / 24};
  const double s = (x - grid_.x_min) / grid_.dx;
  i0 = static_cast<int>(std::floor(s + 0.5)) - 2;
  double d[5];
  for (int m = 0; m < 5; ++m) d[m] = s - (i0 + m);
  for (int k = 0; k < 5; ++k) {
    double l = inv_den[k];
    for (int m = 0; m < 5; ++m)
      if (m != k) l *= d[m];
    w[k] = l;
  }
}

double Tank::eta_at(double x, const std::vector<double>& eta) const {
  int i0;
  double w[5];
  stencil5(x, i0, w);
  double s = 0.0;
  for (int k = 0; k < 5; ++k) s += w[k] * eta[map_index(i0 + k, grid_.nx, cfg_.periodic)];
  return s;
}

const std::vector<double>& Tank::nodal_u() {
  if (!kin_valid_) {
    solve_present();
    solver_->set_surface(eta_.data());
    solver_->velocities(Phi_, u_nodes_, w_nodes_);
    kin_valid_ = true;
  }
  return u_nodes_;
}

const std::vector<double>& Tank::nodal_w() {
  nodal_u();
  return w_nodes_;
}

Tank::Kinematics Tank::kinematics(double t) {
  return {t, eta_, nodal_u(), nodal_w()};
}

void Tank::velocity_at(double x, double z, double& u, double& w) {
  sample_velocity(x, z, eta_.data(), nodal_u().data(), nodal_w().data(), u, w);
}

void Tank::velocity_at(double x, double z, const Kinematics& k, double& u, double& w) const {
  sample_velocity(x, z, k.eta.data(), k.u.data(), k.w.data(), u, w);
}

void Tank::sample_velocity(double x, double z, const double* eta, const double* U,
                           const double* W, double& u, double& w) const {
  const int nx = grid_.nx, nz = grid_.nz;
  int i0;
  double wxs[5];
  stencil5(x, i0, wxs);
  double eta_p = 0.0, h_p = 0.0;
  int cols[5];
  for (int k = 0; k < 5; ++k) {
    cols[k] = map_index(i0 + k, nx, cfg_.periodic);
    eta_p += wxs[k] * eta[cols[k]];
    h_p += wxs[k] * h_[cols[k]];
  }
  const double sig = std::clamp((z + h_p) / (eta_p + h_p), 0.0, 1.0);
  const int r = std::min(5, nz);
  int j0 = 0;
  while (j0 + 1 < nz && grid_.sigma[j0 + 1] <= sig) ++j0;
  j0 = std::clamp(j0 - (r - 1) / 2, 0, nz - r);
  double ws[5], d[5];
  for (int q = 0; q < r; ++q) d[q] = sig - grid_.sigma[j0 + q];
  const double* inv_den = &sigma_inv_den_[static_cast<std::size_t>(j0) * 5];
  for (int m = 0; m < r; ++m) {
    double l = inv_den[m];
    for (int q = 0; q < r; ++q)
      if (q != m) l *= d[q];
    ws[m] = l;
  }
  // Mirror images across a wall change the sign of u (odd in x) but not of w. (Sums in
  // locals: through the references the compiler must store at every term.)
  double su = 0.0, sw = 0.0;
  for (int k = 0; k < 5; ++k) {
    const int q = i0 + k;
    const double usign = (!cfg_.periodic && (q < 0 || q > nx - 1)) ? -1.0 : 1.0;
    const double* Uc = U + cols[k] * nz + j0;
    const double* Wc = W + cols[k] * nz + j0;
    double cu = 0.0, cw = 0.0;
    for (int m = 0; m < r; ++m) {
      cu += ws[m] * Uc[m];
      cw += ws[m] * Wc[m];
    }
    su += wxs[k] * usign * cu;
    sw += wxs[k] * cw;
  }
  u = su;
  w = sw;
}

double Tank::volume() const {
  double v = 0.0;
  for (int i = 0; i < grid_.nx; ++i) {
    double wgt = grid_.dx;
    if (!cfg_.periodic && (i == 0 || i == grid_.nx - 1)) wgt *= 0.5;
    v += (eta_[i] + h_[i]) * wgt;
  }
  return v;
}

}  // namespace hywave::fnpf

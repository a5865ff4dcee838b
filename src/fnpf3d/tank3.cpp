#include "fnpf3d/tank3.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/error.hpp"
#include "fnpf/stencils.hpp"

namespace hywave::fnpf3d {

namespace {
Bed sample_bed(const Grid3& g, const std::function<double(double, double)>& depth) {
  const int nx = g.nx, ny = g.ny, ns = nx * ny;
  Bed b;
  b.h.resize(ns);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double h = depth(g.x(i), g.y(j));
      if (!(h > 0.0))
        throw ParameterError("depth", fmt::format("still-water depth is {} m at (x, y) = ({}, {}) m; "
                                                  "the FNPF needs a wet bed (h > 0) everywhere",
                                                  h, g.x(i), g.y(j)));
      b.h[j * nx + i] = h;
    }
  std::vector<double> hh;
  g.to_halo(b.h.data(), hh);
  for (auto* v : {&b.hx, &b.hy, &b.hxx, &b.hyy}) v->resize(ns);
  g.ddx(hh.data(), b.hx.data(), g.gx.wx1);
  g.ddx(hh.data(), b.hxx.data(), g.gx.wx2);
  g.ddy(hh.data(), b.hy.data(), g.gy.wx1);
  g.ddy(hh.data(), b.hyy.data(), g.gy.wx2);
  return b;
}
}  // namespace

Tank3::Tank3(const Tank3Config& cfg, const std::function<double(double, double)>& depth)
    : cfg_(cfg),
      grid_(cfg.x_min, cfg.x_max, cfg.nx, cfg.x_sides, cfg.y_min, cfg.y_max, cfg.ny, cfg.y_sides,
            cfg.nz, cfg.order, cfg.clustered, cfg.stretch) {
  Bed bed = sample_bed(grid_, depth);
  bed_h_ = bed.h;
  solver_ = std::make_unique<Laplace3>(grid_, std::move(bed), cfg.solver, cfg.multigrid);
  const std::size_t ns = grid_.surface_nodes();
  for (auto* v : {&eta_, &phi_s_, &e_tmp_, &p_tmp_, &w_s_, &px_, &py_}) v->assign(ns, 0.0);
  for (int s = 0; s < 4; ++s) k_eta_[s].assign(ns, 0.0), k_phi_[s].assign(ns, 0.0);
  Phi_.assign(static_cast<std::size_t>(grid_.columns()) * grid_.nz, 0.0);
}

void Tank3::add_zone(Zone3 z) {
  if (z.kind == fnpf::ZoneKind::coupling)
    throw ParameterError("zone", "the 3D FNPF has generate and absorb zones only (no coupling zone)");
  const bool along_x = z.axis == Axis::x;
  const double lo = along_x ? z.x_min : z.y_min, hi = along_x ? z.x_max : z.y_max;
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo))
    throw ParameterError("zone", fmt::format("a relaxation zone needs a finite width along its axis "
                                             "({}: {} to {} m)", along_x ? "x" : "y", lo, hi));
  z.nodes.clear(), z.gamma.clear();
  const double eps = 1e-12;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) {
      const double x = grid_.x(i), y = grid_.y(j);
      if (x < z.x_min - eps || x > z.x_max + eps || y < z.y_min - eps || y > z.y_max + eps) continue;
      const double c = along_x ? x : y;
      const double chi = z.interior_at_max ? (hi - c) / (hi - lo) : (c - lo) / (hi - lo);
      z.nodes.push_back(j * grid_.nx + i);
      z.gamma.push_back(fnpf::relaxation_weight(chi, z.beta));
    }
  zones_.push_back(std::move(z));
}

void Tank3::set_state(const std::vector<double>& eta, const std::vector<double>& phi_s) {
  const std::size_t ns = grid_.surface_nodes();
  if (eta.size() != ns || phi_s.size() != ns)
    throw ParameterError("state", fmt::format("the initial state has {} and {} values for {} surface "
                                              "nodes (nx*ny, index j*nx + i)", eta.size(), phi_s.size(), ns));
  eta_ = eta, phi_s_ = phi_s;
  history_ = 0;
  solver_->set_surface(eta_.data());
  if (!solver_->solve(phi_s_.data(), Phi_))
    throw UnstableError("the 3D Laplace solver did not converge on the initial state", 0.0,
                        fmt::format("3D FNPF domain [{}, {}] x [{}, {}] m", cfg_.x_min, cfg_.x_max,
                                    cfg_.y_min, cfg_.y_max),
                        "check the initial wave (steepness) or raise solver.max_iterations");
  phi_present_ = true;
  kin_valid_ = false;
}

void Tank3::solve_present() {
  if (phi_present_) return;
  solver_->set_surface(eta_.data());
  if (!solver_->solve(phi_s_.data(), Phi_))
    throw UnstableError("the 3D Laplace solver (GMRES) did not converge on the updated state", t_,
                        fmt::format("3D FNPF domain [{}, {}] x [{}, {}] m", cfg_.x_min, cfg_.x_max,
                                    cfg_.y_min, cfg_.y_max),
                        "a smaller time step or a finer grid");
  phi_present_ = true;
}

void Tank3::initial_guess(int stage) {
  if (history_ < 1) return;
  const auto& p1 = phi_prev_[stage];
  if (history_ < 2) {
    Phi_ = p1;
    return;
  }
  const auto& p2 = phi_prev2_[stage];
  const long n = static_cast<long>(Phi_.size());
#pragma omp parallel for schedule(static) if (n >= (1 << 14))
  for (long q = 0; q < n; ++q) Phi_[q] = 2.0 * p1[q] - p2[q];
}

void Tank3::rhs(const std::vector<double>& eta, const std::vector<double>& phi_s,
                std::vector<double>& deta, std::vector<double>& dphi, int stage, double t) {
  const int ns = grid_.surface_nodes();
  solver_->set_surface(eta.data());
  const bool solved = stage == 0 && phi_present_;  // the present state's solve (fnpf::Tank)
  if (stage > 0) initial_guess(stage);
  if (!solved && !solver_->solve(phi_s.data(), Phi_)) {
    const auto big = std::max_element(eta.begin(), eta.end(), [](double p, double q) { return std::abs(p) < std::abs(q); });
    const int n = static_cast<int>(big - eta.begin());
    throw UnstableError("the 3D Laplace solver (GMRES) did not converge", t,
                        fmt::format("3D FNPF, largest |eta| = {:.4g} m at (x, y) = ({:.3f}, {:.3f}) m",
                                    std::abs(*big), grid_.x(n % grid_.nx), grid_.y(n / grid_.nx)),
                        "a smaller time step or a finer grid; the wave may be breaking, which the "
                        "potential-flow model cannot represent");
  }
  if (stage == 0) phi_present_ = true;
  if (stage > 0) {
    std::swap(phi_prev2_[stage], phi_prev_[stage]);
    std::vector<double>& kept = phi_prev_[stage];
    kept.resize(Phi_.size());
    const long n = static_cast<long>(Phi_.size());
#pragma omp parallel for schedule(static) if (n >= (1 << 14))
    for (long q = 0; q < n; ++q) kept[q] = Phi_[q];
  }
  solver_->surface_w(Phi_, w_s_.data());
  const std::vector<double>& ex = solver_->eta_x();
  const std::vector<double>& ey = solver_->eta_y();
  grid_.to_halo(phi_s.data(), halo_);
  grid_.ddx(halo_.data(), px_.data(), grid_.gx.wx1);
  grid_.ddy(halo_.data(), py_.data(), grid_.gy.wx1);
  const double g = cfg_.gravity;
  for (int n = 0; n < ns; ++n) {
    const double w = w_s_[n], px = px_[n], py = py_[n], s = 1.0 + ex[n] * ex[n] + ey[n] * ey[n];
    deta[n] = -ex[n] * px - ey[n] * py + w * s;                                 // (P6)
    dphi[n] = -g * eta[n] - 0.5 * px * px - 0.5 * py * py + 0.5 * w * w * s;  // (P7)
  }
}

void Tank3::step(double t, double dt) {
  const int ns = grid_.surface_nodes();
  static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};  // classical RK4
  rhs(eta_, phi_s_, k_eta_[0], k_phi_[0], 0, t);
  for (int s = 1; s < 4; ++s) {
    const double f = c[s] * dt;
    for (int n = 0; n < ns; ++n) {
      e_tmp_[n] = eta_[n] + f * k_eta_[s - 1][n];
      p_tmp_[n] = phi_s_[n] + f * k_phi_[s - 1][n];
    }
    rhs(e_tmp_, p_tmp_, k_eta_[s], k_phi_[s], s, t + f);
  }
  for (int n = 0; n < ns; ++n) {
    eta_[n] += dt / 6.0 * (k_eta_[0][n] + 2 * k_eta_[1][n] + 2 * k_eta_[2][n] + k_eta_[3][n]);
    phi_s_[n] += dt / 6.0 * (k_phi_[0][n] + 2 * k_phi_[1][n] + 2 * k_phi_[2][n] + k_phi_[3][n]);
  }
  ++steps_;
  phi_present_ = false;
  kin_valid_ = false;
  history_ = std::min(history_ + 1, 2);
  t_ = t + dt;
  relax(t + dt, dt);
  check_state(t + dt);
}

double Tank3::node_weight(int i, int j) const {
  double w = grid_.dx * grid_.dy;
  if (!grid_.periodic_x() && (i == 0 || i == grid_.nx - 1)) w *= 0.5;
  if (!grid_.periodic_y() && (j == 0 || j == grid_.ny - 1)) w *= 0.5;
  return w;
}

void Tank3::relax(double t, double dt) {
  for (const Zone3& z : zones_) {
    const double rate_dt = z.tau > 0 ? dt / z.tau : 0.0;  // tau > 0: exact over the step
    for (std::size_t m = 0; m < z.nodes.size(); ++m) {
      const int n = z.nodes[m], i = n % grid_.nx, j = n / grid_.nx;
      double eta_t = 0.0, phi_t = 0.0;
      if (z.target) z.target(grid_.x(i), grid_.y(j), t, eta_t, phi_t);
      const double gm = z.tau > 0 ? std::exp(-(1.0 - z.gamma[m]) * rate_dt) : z.gamma[m];
      const double new_eta = gm * eta_[n] + (1.0 - gm) * eta_t;
      relax_inflow_ += (new_eta - eta_[n]) * node_weight(i, j);
      eta_[n] = new_eta;
      phi_s_[n] = gm * phi_s_[n] + (1.0 - gm) * phi_t;
    }
  }
}

void Tank3::check_state(double t) const {
  for (int n = 0; n < grid_.surface_nodes(); ++n) {
    const double x = grid_.x(n % grid_.nx), y = grid_.y(n / grid_.nx);
    if (!std::isfinite(eta_[n]) || !std::isfinite(phi_s_[n]))
      throw UnstableError("the free surface became NaN/inf", t,
                          fmt::format("3D FNPF (x, y) = ({:.3f}, {:.3f}) m", x, y),
                          "a smaller time step, or a finer grid");
    if (eta_[n] + bed_h_[n] <= 0.05 * bed_h_[n])
      throw UnstableError("the water column ran dry", t,
                          fmt::format("3D FNPF (x, y) = ({:.3f}, {:.3f}) m (eta = {:.4g} m, h = {:.4g} m)",
                                      x, y, eta_[n], bed_h_[n]),
                          "the wave is too high for this depth (it would break); lower the wave height");
  }
}

void Tank3::stencil5(double s, int& i0, double w[5]) {
  // Lagrange weights on the unit-spaced nodes i0..i0+4 around s: denominators 24, -6, 4, -6, 24
  static constexpr double inv_den[5] = {1.0 / 24, -1.0 / 6, 1.0 / 4, -1.0 / 6, 1.0 / 24};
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

double Tank3::eta_at(double x, double y) const {
  int i0, j0;
  double wx[5], wy[5];
  stencil5((x - cfg_.x_min) / grid_.dx, i0, wx);
  stencil5((y - cfg_.y_min) / grid_.dy, j0, wy);
  double s = 0.0;
  for (int q = 0; q < 5; ++q) {
    const int j = map_index(j0 + q, grid_.ny, grid_.periodic_y());
    for (int p = 0; p < 5; ++p) s += wy[q] * wx[p] * eta_[j * grid_.nx + map_index(i0 + p, grid_.nx, grid_.periodic_x())];
  }
  return s;
}

void Tank3::nodal_velocities() {
  if (kin_valid_) return;
  solve_present();
  solver_->set_surface(eta_.data());
  solver_->velocities(Phi_, u_nodes_, v_nodes_, w_nodes_);
  kin_valid_ = true;
}

Velocity3 Tank3::velocity_at(double x, double y, double z) {
  nodal_velocities();
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  int i0, j0;
  double wx[5], wy[5];
  stencil5((x - cfg_.x_min) / grid_.dx, i0, wx);
  stencil5((y - cfg_.y_min) / grid_.dy, j0, wy);
  double eta_p = 0.0, h_p = 0.0;
  for (int q = 0; q < 5; ++q)
    for (int p = 0; p < 5; ++p) {
      const int n = map_index(j0 + q, ny, grid_.periodic_y()) * nx + map_index(i0 + p, nx, grid_.periodic_x());
      eta_p += wy[q] * wx[p] * eta_[n];
      h_p += wy[q] * wx[p] * bed_h_[n];
    }
  const double sig = std::clamp((z + h_p) / (eta_p + h_p), 0.0, 1.0);
  const std::vector<double>& levels = grid_.sigma();
  const int r = std::min(5, nz);
  int k0 = 0;
  while (k0 + 1 < nz && levels[k0 + 1] <= sig) ++k0;
  k0 = std::clamp(k0 - (r - 1) / 2, 0, nz - r);
  const std::vector<double> ws =
      fnpf::lagrange_weights(sig, std::vector<double>(levels.begin() + k0, levels.begin() + k0 + r));
  // mirror images across a wall: the normal velocity changes sign
  Velocity3 out;
  for (int q = 0; q < 5; ++q) {
    const int jq = j0 + q;
    const double vsign = (!grid_.periodic_y() && (jq < 0 || jq > ny - 1)) ? -1.0 : 1.0;
    for (int p = 0; p < 5; ++p) {
      const int ip = i0 + p;
      const double usign = (!grid_.periodic_x() && (ip < 0 || ip > nx - 1)) ? -1.0 : 1.0;
      const std::size_t base = static_cast<std::size_t>(map_index(jq, ny, grid_.periodic_y()) * nx +
                                                        map_index(ip, nx, grid_.periodic_x())) * nz + k0;
      double cu = 0.0, cv = 0.0, cw = 0.0;
      for (int m = 0; m < r; ++m) {
        cu += ws[m] * u_nodes_[base + m];
        cv += ws[m] * v_nodes_[base + m];
        cw += ws[m] * w_nodes_[base + m];
      }
      const double wgt = wy[q] * wx[p];
      out.u += wgt * usign * cu;
      out.v += wgt * vsign * cv;
      out.w += wgt * cw;
    }
  }
  return out;
}

double Tank3::volume() const {
  double v = 0.0;
  for (int j = 0; j < grid_.ny; ++j)
    for (int i = 0; i < grid_.nx; ++i) v += (eta_[j * grid_.nx + i] + bed_h_[j * grid_.nx + i]) * node_weight(i, j);
  return v;
}

void Tank3::serialize(Archive& a) {
  a.section("fnpf3d.tank");
  a.expect(static_cast<std::int64_t>(grid_.surface_nodes()), "a 3D FNPF domain's surface nodes");
  a.expect(static_cast<std::uint64_t>(zones_.size()), "a 3D FNPF domain's relaxation zones");
  a(eta_), a(phi_s_), a(Phi_), a(phi_present_);
  for (int s = 0; s < 4; ++s) a(phi_prev_[s]), a(phi_prev2_[s]);
  a(history_), a(relax_inflow_), a(t_), a(steps_);
  a(*solver_);
  if (!a.loading()) return;
  kin_valid_ = false;
  const std::size_t ns = grid_.surface_nodes();
  if (eta_.size() != ns || phi_s_.size() != ns ||
      Phi_.size() != static_cast<std::size_t>(grid_.columns()) * grid_.nz)
    throw ArchiveError("checkpoint: a 3D FNPF state has the wrong node count");
}

}  // namespace hywave::fnpf3d

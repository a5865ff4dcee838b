// Open particles (paper §4.2.3): u_x from the far field; w and p reconstructed by moving
// least squares (P22-P30) at interpolation nodes on the open/relaxation interface, then
// carried to each open particle with the reconstructed gradient (P31).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "coupling/open_boundary.hpp"
#include "sph/fluid.hpp"

namespace hywave::coupling {

using sph::Kind;

namespace {

// A field value and its gradient at a node.
using NodeFit = OpenEnd::NodeFit;

// Weighted least squares about the node with basis q (P23) in coordinates scaled by h:
// q = [1, X, Z, X^2, XZ, Z^2], X = (x - x_n)/h. Minimising (P24) gives G c = H F (P25-P28)
// and, at the node itself, f_h = c_0 and grad f_h = (c_1, c_2)/h: the basis is centred on
// the node, so (P29)'s shape functions reduce to the first row of G^-1 H, and (P30)'s
// derivative to the linear coefficients (the "diffuse" derivative, exact for quadratic
// fields like (P30) itself). Falls back to the linear basis, then to a Shepard value with
// zero gradient, where G is singular (few or collinear neighbours: next to the surface).
// A fit is accepted only where it is plausible: its values within the neighbours' range
// and |grad p| <= 2 rho0 g (a pressure gradient balances gravity plus an acceleration below
// g in waves that do not break). One-sided fits next to the surface can pass the condition
// test and still extrapolate far beyond the neighbours' values (docs/theory.md).
struct Plausible {
  double pmin, pmax, wmin, wmax, grad_p_max;
  bool operator()(const NodeFit& f) const {
    // the range widened by a tenth of itself: a node level with its lowest neighbours has
    // the range's end as its exact value, which round-off may put just outside
    const double ep = 0.1 * (pmax - pmin), ew = 0.1 * (wmax - wmin);
    return f.p >= pmin - ep && f.p <= pmax + ep && f.w >= wmin - ew && f.w <= wmax + ew &&
           std::hypot(f.dpdx, f.dpdz) <= grad_p_max;
  }
};

template <int N>
bool solve_fit(const std::vector<std::array<double, 5>>& nb, double h, const Plausible& ok,
               NodeFit& f) {
  Eigen::Matrix<double, N, N> G = Eigen::Matrix<double, N, N>::Zero();
  Eigen::Matrix<double, N, 2> B = Eigen::Matrix<double, N, 2>::Zero();
  for (const auto& e : nb) {  // e = {X, Z, weight, p, w}
    Eigen::Matrix<double, N, 1> q;
    q(0) = 1.0;
    q(1) = e[0];
    q(2) = e[1];
    if constexpr (N == 6) {
      q(3) = e[0] * e[0];
      q(4) = e[0] * e[1];
      q(5) = e[1] * e[1];
    }
    G.noalias() += e[2] * q * q.transpose();  // (P26)
    B.col(0) += e[2] * e[3] * q;              // H F (P27-P28), pressure
    B.col(1) += e[2] * e[4] * q;              //                vertical velocity
  }
  Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(G);
  if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-6)) return false;
  const Eigen::Matrix<double, N, 2> c = ldlt.solve(B);
  if (!c.allFinite()) return false;
  f = {true, c(0, 0), c(1, 0) / h, c(2, 0) / h, c(0, 1), c(1, 1) / h, c(2, 1) / h};
  return ok(f);
}

}  // namespace

void OpenEnd::set_open(sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K,
                       double t, OpenBoundaryLedger& L) const {
  fit_interface_nodes(P, cells, K, t, L);
  carry_to_open_particles(P, t);
}

// The reconstruction (P22-P30) at each interface node into fit_: MLS, or Shepard where it fails
void OpenEnd::fit_interface_nodes(const sph::Particles& P, const sph::CellList& cells,
                                  const sph::Kernel& K, double t, OpenBoundaryLedger& L) const {
  // The weight W_q (P24): the renormalised Gaussian with the run's h (the paper's), whatever
  // the run's kernel: Wendland C2's 2h support holds too few particles on the node's one
  // (relaxation) side for six coefficients, and the fit falls back to linear at about half
  // the nodes (docs/theory.md). The query is wider than the cell list's cells, hence
  // for_each_within (valid: particles moved < skin/2 since the build).
  const double dx = s_.dx, h = K.h();
  const sph::Kernel Wq(sph::KernelType::gaussian, h);
  const double sup2 = Wq.support2();
  const double xn = geo_.x_open;
  const double eta_n = far_.eta(xn, t);
  const long nnodes = std::max(1L, static_cast<long>(std::ceil((eta_n - z_bed_open_) / dx)) + 1);
  std::vector<NodeFit>& fit = fit_;
  fit.assign(static_cast<std::size_t>(nnodes), NodeFit{});
  std::vector<std::array<double, 5>>& nb = fit_neighbours_;
  for (long k = 0; k < nnodes; ++k) {
    const double zn = z_bed_open_ + (k + 0.5) * dx;
    nb.clear();
    double sw = 0.0, swp = 0.0, sww = 0.0;
    Plausible ok{1e300, -1e300, 1e300, -1e300, 2.0 * s_.fluid.rho0 * s_.fluid.g};
    // relaxation particles, and the bed's ghosts (their mirrored values give the fit its
    // lower half next to the bed; paper: relaxation particles only)
    cells.for_each_within(xn, zn, Wq.support() + (cells.cell() - K.support()), [&](std::size_t j) {
      if (P.kind[j] != Kind::relaxation && P.kind[j] != Kind::ghost) return;
      const double dxj = P.x[j] - xn, dzj = P.z[j] - zn, r2 = dxj * dxj + dzj * dzj;
      if (r2 >= sup2) return;
      const double wq = Wq.W(r2) * P.m[j] / P.rho[j];  // W_q V_j
      nb.push_back({dxj / h, dzj / h, wq, P.p[j], P.w[j]});
      sw += wq;
      swp += wq * (P.p[j] + P.rho[j] * s_.fluid.g * dzj);  // carried hydrostatically to the node
      sww += wq * P.w[j];
      ok.pmin = std::min(ok.pmin, P.p[j]);
      ok.pmax = std::max(ok.pmax, P.p[j]);
      ok.wmin = std::min(ok.wmin, P.w[j]);
      ok.wmax = std::max(ok.wmax, P.w[j]);
    });
    NodeFit& f = fit[static_cast<std::size_t>(k)];
    // a node in or above the surface layer (fluid fraction below 0.3, as the ghosts') gets
    // no reconstruction: the open particles there take the highest node below
    if (sw < 0.3) continue;
    if (s_.fit_terms == 6) {
      if (nb.size() >= 10 && solve_fit<6>(nb, h, ok, f)) continue;
      ++L.mls_fallbacks;
    }
    if (s_.fit_terms >= 3) {
      if (nb.size() >= 4 && solve_fit<3>(nb, h, ok, f)) continue;
      if (s_.fit_terms == 3) ++L.mls_fallbacks;
    }
    // Shepard value, hydrostatic gradient
    f = {true, swp / sw, 0.0, -s_.fluid.rho0 * s_.fluid.g, sww / sw, 0.0, 0.0};
  }
}

// Each open particle's u_x = u_x^F, and its w and p from the two nodes bracketing it (P31)
void OpenEnd::carry_to_open_particles(sph::Particles& P, double t) const {
  const double dx = s_.dx;
  const std::vector<NodeFit>& fit = fit_;
  const long nnodes = static_cast<long>(fit.size());
  int top = -1;
  for (long k = 0; k < nnodes; ++k)
    if (fit[static_cast<std::size_t>(k)].ok) top = static_cast<int>(k);
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::open || !claims(P.x[i])) continue;
    P.u[i] = far_.velocity(P.x[i], P.z[i], t).u;  // u_x = u_x^F
    if (top < 0) continue;  // no reconstruction: keep w and p
    // the two nodes bracketing the particle vertically, weights as the segments' (P16-P17)
    const double s = (P.z[i] - z_bed_open_) / dx - 0.5;
    long k1 = std::clamp(static_cast<long>(std::floor(s)), 0L, static_cast<long>(top));
    long k2 = std::min(k1 + 1, static_cast<long>(top));
    while (k1 > 0 && !fit[k1].ok) --k1;
    if (!fit[k2].ok) k2 = k1;
    if (!fit[k1].ok) k1 = k2;
    const double w2 = k2 == k1 ? 0.0 : std::clamp(s - k1, 0.0, 1.0);
    double p = 0.0, w = 0.0;
    for (const auto& [k, wk] : {std::pair{k1, 1.0 - w2}, std::pair{k2, w2}}) {
      const NodeFit& f = fit[static_cast<std::size_t>(k)];
      const double ddz = P.z[i] - (z_bed_open_ + (k + 0.5) * dx);
      // (P31) with the Neumann condition the paper states for the open boundary's pressure
      // (dp/dn = 0 across it): the node's value carried vertically with its dp/dz, not
      // horizontally: the one-sided fit's dp/dx is poorly determined at the edge of its data.
      p += wk * (f.p + ddz * f.dpdz);
      // w: the nodes' values without the gradient carry: w is small in the relaxation zone,
      // its gradient dominated by particle disorder, which the carry would amplify over the
      // open zone's width and feed back (docs/theory.md).
      w += wk * f.w;
    }
    P.p[i] = p;
    P.w[i] = w;
    P.rho[i] = s_.fluid.density(p);
  }
}

}  // namespace hywave::coupling

// Fourier stream-function wave (Rienecker & Fenton 1981; Fenton 1988, "The numerical solution
// of steady water wave problems", Computers & Geosciences 14:357-368).
//
// Frame moving with the wave at speed c: X = x - x_ref - c t, Y = z + d (height above the
// bed), steady flow, stream function (U = psi_Y, V = -psi_X) and potential (U = Phi_X):
//   psi(X, Y) = -ubar Y + sum_{j=1..N} B_j sinh(j k Y) / cosh(j k d) cos(j k X)
//   Phi(X, Y) = -ubar X + sum_{j=1..N} B_j cosh(j k Y) / cosh(j k d) sin(j k X)
// Laplace and the bed condition (psi = 0 at Y = 0) hold term by term. Unknowns:
//   k, eta_0..eta_N (surface Y at X_m = m L / 2N, crest m = 0 to trough m = N),
//   B_1..B_N, ubar (mean fluid speed in the wave frame), Q (volume flux), R (Bernoulli).
// Equations (2N + 5):
//   kinematic  psi(X_m, eta_m) = -Q                                   m = 0..N
//   dynamic    (U^2 + V^2)/2 + g eta_m = R                            m = 0..N
//   mean depth trapezoidal mean of eta_m over a half wavelength = d
//   height     eta_0 - eta_N = H
//   period     k c T = 2 pi, with c = ubar + c_E: the mean Eulerian current (time mean of u
//              at a fixed point) is c_E = c - ubar, so Stokes' first definition of the wave
//              speed is c_E = 0 (the second, zero mass transport, would be c = Q/d).
// Solved dimensionless (d = g = 1) by Newton's method with the analytic Jacobian, from the
// exact zero-height state through a few height steps (Fenton 1988, sec. 3: each step starts
// from the linear extrapolation of the previous two solutions), to max |residual| <= 1e-10.
//
// Fixed frame: u = c + U, w = V, and
//   phi(x, z, t) = (c - ubar) X + sum_j B_j cosh(j k Y)/cosh(j k d) sin(j k X) + (c^2/2 + g d - R) t.
// Drift constant: phi_t = -c (c + U) + f'(t) and |grad phi|^2 / 2 = c^2/2 + c U + (U^2+V^2)/2,
// so at the surface phi_t + |grad phi|^2/2 + g z = f' - c^2/2 + (U^2+V^2)/2 + g (Y - d)
//   = f' - c^2/2 + R - g d,
// which vanishes (zero Bernoulli constant in the fixed frame, i.e. the free-surface dynamic
// condition d phi_s/dt = -g eta - phi_s,x^2/2 + w^2 (1 + eta_x^2)/2) iff f' = c^2/2 + g d - R.
//
// The surface between collocation points is the streamline psi = -Q itself (a Newton solve
// in Y started from the cosine interpolation of eta_m), so the kinematic condition holds to
// round-off everywhere and the dynamic one to the truncation error of the N-term series.
#include "waves/stream_function_wave.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/error.hpp"

namespace hywave::waves {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kNewtonTolerance = 1e-10;
constexpr int kMaxOrder = 128;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Dimensionless problem (lengths / d, velocities / sqrt(g d), times / sqrt(d / g)).
struct Problem {
  int n;             // Fourier order N
  double height;     // H / d
  double period;     // T sqrt(g / d)
  double current;    // c_E / sqrt(g d)
  std::vector<double> cos_t, sin_t;  // cos, sin of i pi / N, i = 0..2N-1

  Problem(int order, double h, double t, double ce) : n(order), height(h), period(t), current(ce) {
    cos_t.resize(2 * n);
    sin_t.resize(2 * n);
    for (int i = 0; i < 2 * n; ++i) {
      cos_t[i] = std::cos(i * std::numbers::pi / n);
      sin_t[i] = std::sin(i * std::numbers::pi / n);
    }
  }
  int size() const { return 2 * n + 5; }
  // Unknown layout.
  static int ik() { return 0; }
  static int ieta(int m) { return 1 + m; }
  int ib(int j) const { return n + 1 + j; }  // j = 1..N
  int iubar() const { return 2 * n + 2; }
  int iq() const { return 2 * n + 3; }
  int ir() const { return 2 * n + 4; }
};

// Residuals F(x) and, if J is given, the analytic Jacobian dF/dx.
// With S_j = sinh(j k eta)/cosh(j k), C_j = cosh(j k eta)/cosh(j k) (computed with decaying
// exponentials), dS_j/dk = j eta C_j - j tanh(j k) S_j, dC_j/dk = j eta S_j - j tanh(j k) C_j,
// dS_j/deta = j k C_j, dC_j/deta = j k S_j.
void evaluate(const Problem& P, const Eigen::VectorXd& x, Eigen::VectorXd& F, Eigen::MatrixXd* J) {
  const int n = P.n;
  const double k = x[Problem::ik()], ubar = x[P.iubar()], Q = x[P.iq()], R = x[P.ir()];
  if (J) J->setZero();
  std::vector<double> dudb(n + 1), dvdb(n + 1);
  const double r = std::exp(-2.0 * k);
  for (int m = 0; m <= n; ++m) {
    const double eta = x[Problem::ieta(m)];
    const double p = std::exp(k * (eta - 1.0)), q = std::exp(-k * (eta + 1.0));
    double pj = 1.0, qj = 1.0, rj = 1.0;
    double kin = -ubar * eta + Q, U = -ubar, V = 0.0;
    double dkin_dk = 0.0, du_dk = 0.0, dv_dk = 0.0, du_deta = 0.0, dv_deta = 0.0;
    for (int j = 1; j <= n; ++j) {
      pj *= p;
      qj *= q;
      rj *= r;
      const double inv = 1.0 / (1.0 + rj);
      const double S = (pj - qj) * inv, C = (pj + qj) * inv, th = (1.0 - rj) * inv;
      const int idx = (j * m) % (2 * n);
      const double cj = P.cos_t[idx], sj = P.sin_t[idx];
      const double B = x[P.ib(j)], jk = j * k;
      kin += B * S * cj;
      U += jk * B * C * cj;
      V += jk * B * S * sj;
      if (J) {
        const double ds_dk = j * eta * C - j * th * S, dc_dk = j * eta * S - j * th * C;
        dkin_dk += B * cj * ds_dk;
        du_dk += B * cj * (j * C + jk * dc_dk);
        dv_dk += B * sj * (j * S + jk * ds_dk);
        du_deta += jk * jk * B * S * cj;
        dv_deta += jk * jk * B * C * sj;
        (*J)(m, P.ib(j)) = S * cj;
        dudb[j] = jk * C * cj;
        dvdb[j] = jk * S * sj;
      }
    }
    F[m] = kin;
    F[n + 1 + m] = 0.5 * (U * U + V * V) + eta - R;
    if (J) {
      auto& A = *J;
      A(m, Problem::ik()) = dkin_dk;
      A(m, Problem::ieta(m)) = U;  // d psi / dY
      A(m, P.iubar()) = -eta;
      A(m, P.iq()) = 1.0;
      const int row = n + 1 + m;
      A(row, Problem::ik()) = U * du_dk + V * dv_dk;
      A(row, Problem::ieta(m)) = U * du_deta + V * dv_deta + 1.0;
      for (int j = 1; j <= n; ++j) A(row, P.ib(j)) = U * dudb[j] + V * dvdb[j];
      A(row, P.iubar()) = -U;
      A(row, P.ir()) = -1.0;
    }
  }
  // Mean depth (trapezoidal rule over crest..trough, exact for the cosine series).
  double mean = 0.0;
  for (int m = 0; m <= n; ++m) {
    const double w = (m == 0 || m == n) ? 0.5 / n : 1.0 / n;
    mean += w * x[Problem::ieta(m)];
    if (J) (*J)(2 * n + 2, Problem::ieta(m)) = w;
  }
  F[2 * n + 2] = mean - 1.0;
  F[2 * n + 3] = x[Problem::ieta(0)] - x[Problem::ieta(n)] - P.height;
  F[2 * n + 4] = k * (ubar + P.current) * P.period - kTwoPi;
  if (J) {
    (*J)(2 * n + 3, Problem::ieta(0)) = 1.0;
    (*J)(2 * n + 3, Problem::ieta(n)) = -1.0;
    (*J)(2 * n + 4, Problem::ik()) = (ubar + P.current) * P.period;
    (*J)(2 * n + 4, P.iubar()) = k * P.period;
  }
}

bool admissible(const Problem& P, const Eigen::VectorXd& x) {
  if (!(x[Problem::ik()] > 0.0)) return false;
  for (int m = 0; m <= P.n; ++m)
    if (!(x[Problem::ieta(m)] > 0.0)) return false;
  return x.allFinite();
}

// Newton's method with step halving; true when max |F| <= kNewtonTolerance. It goes on to the
// round-off floor (quadratic convergence makes that one or two more steps).
bool newton(const Problem& P, Eigen::VectorXd& x, double& residual) {
  const int sz = P.size();
  Eigen::VectorXd F(sz), Ft(sz);
  Eigen::MatrixXd J(sz, sz);
  evaluate(P, x, F, &J);
  residual = F.lpNorm<Eigen::Infinity>();
  for (int it = 0; it < 60 && std::isfinite(residual); ++it) {
    if (residual <= 1e-14) break;
    const Eigen::VectorXd dx = J.partialPivLu().solve(-F);
    double alpha = 1.0;
    bool accepted = false;
    Eigen::VectorXd xt;
    for (int ls = 0; ls < 12 && !accepted; ++ls, alpha *= 0.5) {
      xt = x + alpha * dx;
      if (!admissible(P, xt)) continue;
      evaluate(P, xt, Ft, nullptr);
      const double rt = Ft.lpNorm<Eigen::Infinity>();
      accepted = std::isfinite(rt) && rt < residual;
    }
    if (!accepted) break;  // no descent: round-off floor reached (or failure)
    x = xt;
    evaluate(P, x, F, &J);
    residual = F.lpNorm<Eigen::Infinity>();
  }
  return std::isfinite(residual) && residual <= kNewtonTolerance;
}

// A wave of one crest per period: the surface falls from crest to trough. Rises far below the
// height (ripples of the truncated series in the flat trough of long waves) are tolerated;
// a rise of 0.1 % of H means Newton has found another branch (e.g. a second crest).
bool single_crested(const Problem& P, const Eigen::VectorXd& x) {
  for (int m = 0; m < P.n; ++m)
    if (x[Problem::ieta(m + 1)] - x[Problem::ieta(m)] > 1e-3 * P.height) return false;
  return x[Problem::ieta(0)] > x[Problem::ieta(P.n)];
}

// Linear dispersion with a uniform current c_E (Doppler shift): (omega - k c_E)^2 = k tanh k,
// by fixed-point iteration on the relative frequency (dimensionless, d = g = 1). Only a first
// guess for Newton: falls back to the no-current value where the iteration does not settle.
double doppler_wavenumber(double omega, double current) {
  const double k0 = waves::wavenumber(omega, 1.0, 1.0);
  double k = k0;
  for (int it = 0; it < 100; ++it) {
    const double rel = omega - k * current;
    if (!(rel > 0.0)) return k0;
    const double kn = waves::wavenumber(rel, 1.0, 1.0);
    if (std::abs(kn - k) <= 1e-14 * kn) return kn;
    k = 0.5 * (k + kn);
  }
  return k0;
}

// The exact zero-height solution (flat surface, uniform flow ubar in the wave frame).
Eigen::VectorXd flat_state(const Problem& P) {
  const double omega = kTwoPi / P.period;
  const double k = doppler_wavenumber(omega, P.current);
  const double ubar = omega / k - P.current;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(P.size());
  x[Problem::ik()] = k;
  for (int m = 0; m <= P.n; ++m) x[Problem::ieta(m)] = 1.0;
  x[P.iubar()] = ubar;
  x[P.iq()] = ubar;
  x[P.ir()] = 0.5 * ubar * ubar + 1.0;
  return x;
}

// Linear (first-order) solution of height h: eta_m = 1 + h/2 cos(m pi / N), and from the
// kinematic condition B_1 tanh k = ubar h/2, i.e. B_1 = (h/2) / omega_r with the relative
// frequency omega_r = k ubar (omega_r^2 = k tanh k).
Eigen::VectorXd linear_state(const Problem& P, double h) {
  Eigen::VectorXd x = flat_state(P);
  const double k = x[Problem::ik()], ubar = x[P.iubar()];
  for (int m = 0; m <= P.n; ++m) x[Problem::ieta(m)] = 1.0 + 0.5 * h * P.cos_t[m];
  x[P.ib(1)] = 0.5 * h / (k * ubar);
  return x;
}

// The solution at H/d = P.height by height stepping from the flat state, and its residual
Eigen::VectorXd step_up_height(const Problem& P, double height, double hb, const std::string& what,
                               int order, double& residual) {
  // Height stepping (Fenton 1988): more steps for steeper and for longer waves (Ursell
  // number U = H L^2 / d^3 of the linear wave), and a step is halved when Newton fails or lands
  // on another solution branch (a surface that is not single-crested).
  const double ratio = height / hb;
  const double lin_l = kTwoPi / doppler_wavenumber(kTwoPi / P.period, P.current);
  const double ursell = P.height * lin_l * lin_l;
  const int steps = 1 + static_cast<int>(10.0 * ratio * ratio + ursell / 400.0);
  const double H = P.height;
  double dh = H / steps, h_done = 0.0, h_prev = 0.0, h_prev2 = 0.0;
  residual = 0.0;
  Eigen::VectorXd x_prev2 = flat_state(P), x_prev = x_prev2, x;
  bool have_solution = false;
  while (h_done < H) {
    double h_try = std::min(h_done + dh, H);
    if (H - h_try < 1e-9 * H) h_try = H;
    if (!have_solution) {
      x = linear_state(P, h_try);
    } else {  // linear extrapolation in height from the last two solutions (h = 0 is exact)
      x = x_prev + (x_prev - x_prev2) * ((h_try - h_prev) / (h_prev - h_prev2));
    }
    Problem Ps = P;
    Ps.height = h_try;
    const bool converged = newton(Ps, x, residual);
    if (converged && single_crested(Ps, x)) {
      x_prev2 = x_prev;
      h_prev2 = h_prev;
      x_prev = x;
      h_prev = h_try;
      h_done = h_try;
      have_solution = true;
      dh = std::min(2.0 * dh, H / steps);
    } else {
      dh *= 0.5;
      if (dh < H / 1024.0) {
        const std::string why =
            converged ? "the solution is not a single-crested wave (the surface rises between "
                        "crest and trough)"
                      : "Newton's method did not converge (residual " + num(residual) + ")";
        throw ParameterError("height", what + ": " + why + " at H/d = " + num(h_try) +
                                           "; lower the height, or raise the order (now " +
                                             std::to_string(order) +
                                             ") for long waves in shallow water (orders far above "
                                             "32 get ill-conditioned for steep deep-water waves)");
      }
    }
  }
  return x_prev;
}

}  // namespace

StreamFunctionWave::StreamFunctionWave(double height, double period, double depth, double g,
                                       double x_ref, int order, double eulerian_current)
    : height_(height), period_(period), depth_(depth), g_(g), x_ref_(x_ref) {
  if (order < 1 || order > kMaxOrder) {
    throw ParameterError("order", "stream-function order N must be in 1.." +
                                      std::to_string(kMaxOrder) + " (got " +
                                      std::to_string(order) + "); 20 suits most waves");
  }
  if (!(std::isfinite(height) && height > 0.0)) {
    throw ParameterError("height", "wave height must be positive (got " + num(height) + " m)");
  }
  const double hb = breaking_height(period, depth, g);
  const std::string what = "stream-function wave H = " + num(height) + " m, T = " + num(period) +
                           " s in d = " + num(depth) + " m (H/H_break = " + num(height / hb) + ")";
  if (height >= hb) {
    throw ParameterError("height",
                         what + " is at or beyond the highest possible wave, H_break = " + num(hb) +
                             " m (Fenton 1990 fit with the linear wavelength); lower the height "
                             "below " + num(hb) + " m or raise the period");
  }
  const double sqrt_gd = std::sqrt(g * depth);
  Problem P(order, height / depth, period * std::sqrt(g / depth), eulerian_current / sqrt_gd);
  double residual;
  const Eigen::VectorXd x = step_up_height(P, height, hb, what, order, residual);
  newton_residual_ = residual;
  const int n = order;

  // Dimensional solution.
  k_ = x[Problem::ik()] / depth;
  ubar_ = x[P.iubar()] * sqrt_gd;
  c_ = (x[P.iubar()] + P.current) * sqrt_gd;
  q_ = x[P.iq()] * depth * sqrt_gd;
  r_ = x[P.ir()] * g * depth;
  drift_rate_ = 0.5 * c_ * c_ + g * depth - r_;
  b_.resize(n);
  inv_1p_r_.resize(n);
  for (int j = 1; j <= n; ++j) {
    b_[j - 1] = x[P.ib(j)] * depth * sqrt_gd;
    inv_1p_r_[j - 1] = 1.0 / (1.0 + std::exp(-2.0 * j * k_ * depth));
  }
  eta_m_.resize(n + 1);
  for (int m = 0; m <= n; ++m) eta_m_[m] = x[Problem::ieta(m)] * depth;
  surface_coefficients(P.cos_t);
  check_no_stagnation(what);
}

// Cosine (DCT-I) coefficients of eta - d: e_j = (2/N) sum''_m (eta_m - d) cos(j m pi / N).
void StreamFunctionWave::surface_coefficients(const std::vector<double>& cos_t) {
  const int n = order();
  e_.assign(n + 1, 0.0);
  for (int j = 0; j <= n; ++j) {
    double s = 0.0;
    for (int m = 0; m <= n; ++m) {
      const double w = (m == 0 || m == n) ? 0.5 : 1.0;
      s += w * (eta_m_[m] - depth_) * cos_t[(j * m) % (2 * n)];
    }
    e_[j] = 2.0 * s / n;
  }
}

// The crest must move slower than the wave (no stagnation point on the surface).
void StreamFunctionWave::check_no_stagnation(const std::string& what) const {
  const int n = order();
  for (int m = 0; m <= n; ++m) {
    const Sums s = sums(m * std::numbers::pi / (n * k_), eta_m_[m]);
    if (!(-ubar_ + s.u < 0.0)) {
      throw ParameterError("height", what + ": the fluid at the surface outruns the wave "
                                            "(breaking); lower the height");
    }
  }
}

double StreamFunctionWave::wavelength() const { return kTwoPi / k_; }

// Sums of the Fourier series at (X, Y); S_j, C_j with decaying exponentials,
// cos(j k X), sin(j k X) by the angle-addition recurrence.
StreamFunctionWave::Sums StreamFunctionWave::sums(double X, double Y) const {
  const double p = std::exp(k_ * (Y - depth_)), q = std::exp(-k_ * (Y + depth_));
  const double c1 = std::cos(k_ * X), s1 = std::sin(k_ * X);
  double pj = 1.0, qj = 1.0, cj = 1.0, sj = 0.0;
  Sums out{0.0, 0.0, 0.0, 0.0};
  const int n = order();
  for (int j = 1; j <= n; ++j) {
    pj *= p;
    qj *= q;
    const double cn = cj * c1 - sj * s1;
    sj = sj * c1 + cj * s1;
    cj = cn;
    const double B = b_[j - 1];
    const double S = (pj - qj) * inv_1p_r_[j - 1], C = (pj + qj) * inv_1p_r_[j - 1];
    const double jk = j * k_;
    out.psi += B * S * cj;
    out.phi += B * C * sj;
    out.u += jk * B * C * cj;
    out.w += jk * B * S * sj;
  }
  return out;
}

double StreamFunctionWave::surface_y(double X) const {
  const int n = order();
  // First guess: cosine interpolation through the collocation points.
  const double c1 = std::cos(k_ * X), s1 = std::sin(k_ * X);
  double cj = 1.0, sj = 0.0, y = depth_ + 0.5 * e_[0];
  for (int j = 1; j <= n; ++j) {
    const double cn = cj * c1 - sj * s1;
    sj = sj * c1 + cj * s1;
    cj = cn;
    y += (j == n ? 0.5 : 1.0) * e_[j] * cj;
  }
  // Newton on psi(X, Y) + Q = 0, d psi / dY = U = -ubar + sum jk B_j C_j cos < 0.
  for (int it = 0; it < 10; ++it) {
    const Sums s = sums(X, y);
    const double dy = (-ubar_ * y + s.psi + q_) / (-ubar_ + s.u);
    y -= dy;
    if (std::abs(dy) <= 1e-15 * depth_) break;
  }
  return y;
}

double StreamFunctionWave::eta(double x, double t) const {
  return surface_y(x - x_ref_ - c_ * t) - depth_;
}

Velocity StreamFunctionWave::velocity(double x, double z, double t) const {
  const Sums s = sums(x - x_ref_ - c_ * t, z + depth_);
  return {c_ - ubar_ + s.u, s.w};
}

double StreamFunctionWave::potential(double x, double z, double t) const {
  const double X = x - x_ref_ - c_ * t;
  const Sums s = sums(X, z + depth_);
  return (c_ - ubar_) * X + s.phi + drift_rate_ * t;
}

}  // namespace hywave::waves

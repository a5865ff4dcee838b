#include "sph/chamber.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "waves/ramp.hpp"

namespace hywave::sph {

Chambers::Chambers(std::vector<ChamberConfig> chambers, const Kernel& K)
    : cfg_(std::move(chambers)), state_(cfg_.size()), surface_(cfg_.size()), h_(K.h()) {
  for (const auto& c : cfg_) {
    if (!(c.x_max > c.x_min) || c.samples < 1 || !(c.filter_time >= 0.0))
      throw std::invalid_argument("chamber '" + c.name + "': needs x_max > x_min, samples >= 1, filter_time >= 0");
    if (c.compressible && !((c.pto == ChamberConfig::Pto::linear && c.coefficient > 0.0) ||
                            (c.pto == ChamberConfig::Pto::quadratic && c.opening_ratio > 0.0)) )
      throw std::invalid_argument("chamber '" + c.name + "': compressible air needs a linear PTO with K > 0 or a quadratic one");
    if (c.compressible && !(c.p_atm > 0.0 && c.gamma > 0.0))
      throw std::invalid_argument("chamber '" + c.name + "': compressible air needs p_atm > 0 and gamma > 0");
  }
  // Wbar(d) = int W(sqrt(d^2 + s^2)) ds over the support (trapezoid rule, 400 intervals),
  // tabulated at 128 intervals of the support
  const int nd = 128, ns = 400;
  const double rs = K.support();
  marginal_step_ = rs / nd;
  marginal_.assign(nd + 2, 0.0);
  for (int j = 0; j <= nd; ++j) {
    const double d = j * marginal_step_, half = std::sqrt(std::max(rs * rs - d * d, 0.0));
    double sum = 0.0;
    for (int q = 0; q <= ns; ++q) {
      const double s = -half + 2.0 * half * q / ns;
      sum += (q == 0 || q == ns ? 0.5 : 1.0) * K.W(d * d + s * s);
    }
    marginal_[j] = sum * 2.0 * half / ns;
  }
  // G(d) = 1/2 + int_0^d Wbar / (2 int_0^support Wbar), d >= 0 (G(-d) = 1 - G(d))
  step_.assign(nd + 2, 0.0);
  for (int j = 1; j <= nd; ++j) step_[j] = step_[j - 1] + 0.5 * (marginal_[j - 1] + marginal_[j]) * marginal_step_;
  const double total = step_[nd];
  for (int j = 0; j <= nd; ++j) step_[j] = 0.5 + 0.5 * step_[j] / total;
  step_[nd + 1] = 1.0;
}

double Chambers::smoothed_step(double d) const {
  const double r = std::abs(d) / marginal_step_;
  const std::size_t j = static_cast<std::size_t>(r);
  const double g = j + 1 >= step_.size() ? 1.0
                                         : step_[j] + (r - static_cast<double>(j)) * (step_[j + 1] - step_[j]);
  return d >= 0.0 ? g : 1.0 - g;
}

double Chambers::surface_at(std::size_t k, double x, double& slope) const {
  const auto& c = cfg_[k];
  const std::vector<double>& eta = surface_[k];
  const std::size_t parts = eta.size();
  slope = 0.0;
  if (parts == 0) return std::nan("");
  if (parts == 1) return eta[0];
  // linear between the parts' midpoints, the end parts' slope beyond them
  const double width = (c.x_max - c.x_min) / static_cast<double>(parts);
  const double r = std::clamp((x - c.x_min) / width - 0.5, 0.0, static_cast<double>(parts - 1));
  const std::size_t q = std::min(static_cast<std::size_t>(r), parts - 2);
  slope = (eta[q + 1] - eta[q]) / width;
  return eta[q] + (r - static_cast<double>(q)) * (eta[q + 1] - eta[q]);
}

double Chambers::air_pressure(double x, double z) const {
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    const auto& c = cfg_[k];
    if (!(x > c.x_min && x < c.x_max && z < c.ceiling) || state_[k].pressure == 0.0) continue;
    double slope;
    const double eta = surface_at(k, x, slope);
    return std::isfinite(eta) ? state_[k].pressure * (1.0 - smoothed_step(eta - z)) : 0.0;
  }
  return 0.0;
}

double Chambers::marginal(double d) const {
  const double r = std::abs(d) / marginal_step_;
  const std::size_t j = static_cast<std::size_t>(r);
  if (j + 1 >= marginal_.size()) return 0.0;
  const double f = r - static_cast<double>(j);
  return (1.0 - f) * marginal_[j] + f * marginal_[j + 1];
}

void Chambers::assign(const Particles& P, std::vector<double>& a_x, std::vector<double>& a_z) const {
  const std::size_t n = P.size();
  a_x.assign(n, 0.0);
  a_z.assign(n, 0.0);
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    const auto& c = cfg_[k];
    const double pc = state_[k].pressure;
    if (pc == 0.0 || surface_[k].empty()) continue;
    const double b = c.x_max - c.x_min;
    double sum = 0.0;  // sum_i V_i Wbar_i over the chamber's water
    for (std::size_t i = 0; i < n; ++i) {
      if (!is_water(P.kind[i]) || !(P.x[i] > c.x_min && P.x[i] < c.x_max && P.z[i] < c.ceiling)) continue;
      double slope;
      const double e = surface_at(k, P.x[i], slope);
      if (!std::isfinite(e) || !std::isfinite(slope)) continue;
      const double wbar = marginal(e - P.z[i]);
      if (wbar == 0.0) continue;
      sum += P.m[i] / P.rho[i] * wbar;
      a_x[i] = wbar * slope;  // (scaled below)
      a_z[i] = -wbar;
    }
    if (!(sum > 0.0)) continue;
    const double scale = pc * b / sum;
    for (std::size_t i = 0; i < n; ++i)
      if (a_z[i] != 0.0 && P.x[i] > c.x_min && P.x[i] < c.x_max) {
        a_x[i] *= scale / P.rho[i];
        a_z[i] *= scale / P.rho[i];
      }
  }
}

double Chambers::level(std::size_t k, const std::function<double(double)>& eta) const {
  const auto& c = cfg_[k];
  double s = 0.0;
  int n = 0;
  for (int q = 0; q < c.samples; ++q) {  // the midpoints of `samples` equal parts
    const double e = eta(c.x_min + (c.x_max - c.x_min) * (q + 0.5) / c.samples);
    if (std::isfinite(e)) s += e, ++n;
  }
  return n ? s / n : std::nan("");
}

double Chambers::pto_pressure(std::size_t k, double t) const {
  const auto& c = cfg_[k];
  const double q = state_[k].flux, b = c.x_max - c.x_min;
  switch (c.pto) {
    case ChamberConfig::Pto::constant: return c.pressure * waves::ramp(t, c.ramp_time);
    case ChamberConfig::Pto::linear: return c.coefficient * q;
    case ChamberConfig::Pto::quadratic: {
      const double cd_eps = c.discharge_coefficient * c.opening_ratio;
      return c.rho_air / (2.0 * cd_eps * cd_eps) * std::abs(q) * q / (b * b);
    }
    case ChamberConfig::Pto::open: return 0.0;
  }
  return 0.0;
}

void Chambers::read_surface(std::size_t k, const std::function<double(double)>& eta) {
  const auto& c = cfg_[k];
  const double b = c.x_max - c.x_min;
  const std::size_t parts = static_cast<std::size_t>(std::max(1.0, std::ceil(b / h_ - 1e-9)));
  surface_[k].resize(parts);
  for (std::size_t q = 0; q < parts; ++q)
    surface_[k][q] = eta(c.x_min + b * (static_cast<double>(q) + 0.5) / static_cast<double>(parts));
}

double Chambers::pto_flux(std::size_t k, double p) const {
  const auto& c = cfg_[k];
  if (c.pto == ChamberConfig::Pto::linear) return p / c.coefficient;
  const double area = c.discharge_coefficient * c.opening_ratio * (c.x_max - c.x_min);
  return std::copysign(area * std::sqrt(2.0 * std::abs(p) / c.rho_air), p);
}

// Backward Euler in the PTO's flux: p = p0 + dt gamma (p_atm + p0) / V (q - q_pto(p)), whose
// right-hand side falls as p rises (q_pto increases with p): one root, found by bisection
// (the orifice's q_pto has an infinite slope at p = 0).
double Chambers::compress(std::size_t k, double q, double t, double dt) const {
  const auto& c = cfg_[k];
  const double p0 = state_[k].pressure, volume = (c.x_max - c.x_min) * (c.ceiling - state_[k].level);
  if (!(volume > 0.0))
    throw UnstableError("the water reached the ceiling of chamber '" + c.name + "'", t,
                        "chambers: " + c.name, "raise its ceiling or reduce the waves");
  const double stiff = dt * c.gamma * (c.p_atm + p0) / volume;
  auto excess = [&](double p) { return p - p0 - stiff * (q - pto_flux(k, p)); };
  double span = stiff * (std::abs(q) + std::abs(pto_flux(k, p0))) + 1.0;
  double lo = p0 - span, hi = p0 + span;
  while (excess(lo) > 0.0) lo -= (span *= 2.0);
  while (excess(hi) < 0.0) hi += (span *= 2.0);
  for (int it = 0; it < 200 && hi - lo > 1e-12 * (1.0 + std::abs(p0)); ++it) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

void Chambers::start(const Reading& eta, double t) {
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    read_surface(k, eta);
    state_[k].level = level(k, eta);
    state_[k].flux = 0.0;
    state_[k].pressure = cfg_[k].compressible ? 0.0 : pto_pressure(k, t);
    state_[k].pto_flux = 0.0;
    state_[k].flux_w = 0.0;
  }
}

void Chambers::update(const Reading& eta, const Reading& w_surface, double t, double dt) {
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    auto& s = state_[k];
    const auto& c = cfg_[k];
    read_surface(k, eta);
    const double now = level(k, eta);
    if (std::isfinite(now) && std::isfinite(s.level) && dt > 0.0) {
      const double q = (c.x_max - c.x_min) * (now - s.level) / dt;
      const double w = c.filter_time > 0.0 ? 1.0 - std::exp(-dt / c.filter_time) : 1.0;
      s.flux += w * (q - s.flux);
      const double q_w = (c.x_max - c.x_min) * level(k, w_surface);
      if (std::isfinite(q_w)) s.flux_w += w * (q_w - s.flux_w);
    }
    s.level = now;
    if (c.compressible) {
      if (dt > 0.0 && std::isfinite(s.level)) s.pressure = compress(k, s.flux, t, dt);
      s.pto_flux = pto_flux(k, s.pressure);
    } else {
      s.pressure = pto_pressure(k, t);
      s.pto_flux = s.flux;
    }
  }
}

void Chambers::serialize(Archive& a) {
  a.section("sph.chambers");
  a.expect(static_cast<std::uint64_t>(state_.size()), "the chambers");
  for (auto& s : state_) a(s.level), a(s.flux), a(s.pressure), a(s.pto_flux), a(s.flux_w);
  for (auto& e : surface_) a(e);
}

}  // namespace hywave::sph

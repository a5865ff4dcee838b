#include "sph/chamber.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hywave::sph {

Chambers::Chambers(std::vector<ChamberConfig> chambers) : cfg_(std::move(chambers)), state_(cfg_.size()) {
  for (const auto& c : cfg_)
    if (!(c.x_max > c.x_min) || c.samples < 1 || !(c.filter_time >= 0.0))
      throw std::invalid_argument("chamber '" + c.name + "': needs x_max > x_min, samples >= 1, filter_time >= 0");
}

void Chambers::assign(const Particles& P, std::vector<double>& p_air) const {
  const std::size_t n = P.size();
  p_air.assign(n, 0.0);
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    const auto& c = cfg_[k];
    const double pc = state_[k].pressure;
    if (pc == 0.0) continue;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (is_water(P.kind[i]) && P.x[i] > c.x_min && P.x[i] < c.x_max && P.z[i] < c.ceiling)
        p_air[i] = pc;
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
    case ChamberConfig::Pto::constant: {
      const double r = c.ramp_time > 0.0 && t < c.ramp_time
                           ? 0.5 * (1.0 - std::cos(std::numbers::pi * std::max(t, 0.0) / c.ramp_time))
                           : 1.0;
      return c.pressure * r;
    }
    case ChamberConfig::Pto::linear: return c.coefficient * q;
    case ChamberConfig::Pto::quadratic: {
      const double cd_eps = c.discharge_coefficient * c.opening_ratio;
      return c.rho_air / (2.0 * cd_eps * cd_eps) * std::abs(q) * q / (b * b);
    }
    case ChamberConfig::Pto::open: return 0.0;
  }
  return 0.0;
}

void Chambers::start(const std::function<double(double)>& eta, double t) {
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    state_[k].level = level(k, eta);
    state_[k].flux = 0.0;
    state_[k].pressure = pto_pressure(k, t);
  }
}

void Chambers::update(const std::function<double(double)>& eta, double t, double dt) {
  for (std::size_t k = 0; k < cfg_.size(); ++k) {
    auto& s = state_[k];
    const auto& c = cfg_[k];
    const double now = level(k, eta);
    if (std::isfinite(now) && std::isfinite(s.level) && dt > 0.0) {
      const double q = (c.x_max - c.x_min) * (now - s.level) / dt;
      const double w = c.filter_time > 0.0 ? 1.0 - std::exp(-dt / c.filter_time) : 1.0;
      s.flux += w * (q - s.flux);
    }
    s.level = now;
    s.pressure = pto_pressure(k, t);
  }
}

void Chambers::serialize(Archive& a) {
  a.section("sph.chambers");
  a.expect(static_cast<std::uint64_t>(state_.size()), "the chambers");
  for (auto& s : state_) a(s.level), a(s.flux), a(s.pressure);
}

}  // namespace hywave::sph

#include "coupling/feedback.hpp"

#include <algorithm>
#include <cmath>

namespace hywave::coupling {

void SurfaceFeedback::add_zone(fnpf::Tank& tank, std::size_t zone, const sph::Flume& flume) {
  Zone z;
  z.tank = &tank;
  z.zone = zone;
  const auto& rz = tank.zones().at(zone);
  for (int i : rz.nodes) {
    z.x.push_back(tank.grid().x(i));
    z.eta_last.push_back(tank.eta()[i]);
  }
  z.u_last.assign(z.x.size(), 0.0);
  z.w_last.assign(z.x.size(), 0.0);
  z.eta_sum.assign(z.x.size(), 0.0);
  z.u_sum.assign(z.x.size(), 0.0);
  z.w_sum.assign(z.x.size(), 0.0);
  sample(z, flume);
  zones_.push_back(std::move(z));
}

void SurfaceFeedback::sample(Zone& z, const sph::Flume& flume) {
  flume.surface_feedback_at(z.x, eta_, u_, w_, ok_);  // (distributed: from the strips' owners)
  for (std::size_t n = 0; n < z.x.size(); ++n) {
    if (ok_[n]) {
      z.eta_last[n] = eta_[n];
      z.u_last[n] = u_[n];
      z.w_last[n] = w_[n];
    } else {
      ++dry_;
    }
  }
}

void SurfaceFeedback::accumulate(const sph::Flume& flume, double dt) {
  dry_ = 0;
  const double t = flume.time();
  for (Zone& z : zones_) {
    sample(z, flume);
    for (std::size_t n = 0; n < z.x.size(); ++n) {
      z.eta_sum[n] += dt * z.eta_last[n];
      z.u_sum[n] += dt * z.u_last[n];
      z.w_sum[n] += dt * z.w_last[n];
    }
    z.weight += dt;
    z.t_sum += dt * t;
    z.t2_sum += dt * t * t;
  }
}

void SurfaceFeedback::smooth(const Zone& z, std::vector<double>& v) const {
  if (!(smoothing_ > 0.0) || v.size() < 3) return;
  const std::vector<double> src = v;
  const double inv2s2 = 0.5 / (smoothing_ * smoothing_), reach = 3.0 * smoothing_;
  for (std::size_t n = 0; n < v.size(); ++n) {
    double s = 0.0, ws = 0.0;
    for (std::size_t q = 0; q < v.size(); ++q) {
      const double d = z.x[q] - z.x[n];
      if (std::abs(d) > reach) continue;
      const double wq = std::exp(-d * d * inv2s2);
      s += wq * src[q];
      ws += wq;
    }
    v[n] = s / ws;
  }
}

std::vector<double> SurfaceFeedback::surface_potential(const std::vector<double>& x,
                                                       const std::vector<double>& eta,
                                                       const std::vector<double>& u,
                                                       const std::vector<double>& w) {
  const std::size_t n = x.size();
  std::vector<double> phi(n, 0.0);
  if (n < 2) return phi;
  std::vector<double> g(n);  // d phi~/dx = u + w eta_x
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
    const double eta_x = (eta[b] - eta[a]) / (x[b] - x[a]);
    g[k] = u[k] + w[k] * eta_x;
  }
  for (std::size_t k = 1; k < n; ++k) phi[k] = phi[k - 1] + 0.5 * (g[k - 1] + g[k]) * (x[k] - x[k - 1]);
  return phi;
}

void SurfaceFeedback::deliver(double t_relax) {
  for (Zone& z : zones_) {
    // the mean since the last delivery; without an SPH step since, the last sample
    std::vector<double> eta = z.eta_last, u = z.u_last, w = z.w_last;
    if (z.weight > 0.0) {
      for (std::size_t n = 0; n < z.x.size(); ++n) {
        eta[n] = z.eta_sum[n] / z.weight;
        u[n] = z.u_sum[n] / z.weight;
        w[n] = z.w_sum[n] / z.weight;
      }
      // carried from its centre to t_relax along the quadratic through the last three
      // means (the line through two while only two exist)
      Zone::Means now{eta, u, w, z.t_sum / z.weight, 0.0};
      now.var = std::max(0.0, z.t2_sum / z.weight - now.t * now.t);
      const double gap = 1e-12 * (1.0 + std::abs(now.t));
      auto& h = z.history;
      const bool two = h.size() == 2 && now.t - h[0].t > gap && h[0].t - h[1].t > gap;
      const bool one = !h.empty() && now.t - h[0].t > gap;
      for (std::size_t n = 0; n < z.x.size(); ++n) {
        auto carry = [&](const std::vector<double> Zone::Means::*f) {
          const double m0 = (now.*f)[n];
          if (two)
            return carry_to(t_relax, {m0, now.t, now.var}, {(h[0].*f)[n], h[0].t, h[0].var},
                            {(h[1].*f)[n], h[1].t, h[1].var});
          if (one) return carry_to(t_relax, m0, now.t, (h[0].*f)[n], h[0].t);
          return m0;
        };
        eta[n] = carry(&Zone::Means::eta);
        u[n] = carry(&Zone::Means::u);
        w[n] = carry(&Zone::Means::w);
      }
      h.insert(h.begin(), std::move(now));
      if (h.size() > 2) h.pop_back();
    }
    smooth(z, eta);
    std::vector<double> w_blend, phi;
    if (kind_ != FeedbackKind::eta) smooth(z, w);
    if (kind_ == FeedbackKind::eta_w) w_blend = w;
    if (kind_ == FeedbackKind::eta_phi) {
      smooth(z, u);
      phi = surface_potential(z.x, eta, u, w);
    }
    z.tank->set_feedback(z.zone, eta, w_blend, phi);
    std::fill(z.eta_sum.begin(), z.eta_sum.end(), 0.0);
    std::fill(z.u_sum.begin(), z.u_sum.end(), 0.0);
    std::fill(z.w_sum.begin(), z.w_sum.end(), 0.0);
    z.weight = 0.0;
    z.t_sum = 0.0;
    z.t2_sum = 0.0;
  }
}

void SurfaceFeedback::serialize(Archive& a) {
  a.section("coupling.feedback");
  a.expect(static_cast<std::uint64_t>(zones_.size()), "the feedback zones");
  for (Zone& z : zones_) {
    a.expect(static_cast<std::uint64_t>(z.x.size()), "a feedback zone's nodes");
    a(z.eta_last), a(z.u_last), a(z.w_last), a(z.eta_sum), a(z.u_sum), a(z.w_sum);
    a(z.weight), a(z.t_sum), a(z.t2_sum);
    std::uint64_t n = z.history.size();
    a(n);
    a.count(n);
    if (a.loading()) z.history.resize(n);
    for (auto& m : z.history) a(m.eta), a(m.u), a(m.w), a(m.t), a(m.var);
  }
  a(dry_);
}

}  // namespace hywave::coupling

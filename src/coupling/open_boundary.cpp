// The open relaxation boundary: zones, kinds by position (§4.2.1), and the step that runs
// the four mechanisms of every end in the paper's order (Fig. 2). The mechanisms are in
// mass_flux.cpp (P14-P19), relaxation_zone.cpp (P20-P21, Fig. 4), open_particles.cpp
// (P22-P31).
#include "coupling/open_boundary.hpp"
#include "sph/fluid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hywave::coupling {

using sph::Kind;

OpenEndGeometry::Where OpenEndGeometry::where(double x) const {
  const double s = xi(x);
  if (s < 0.0) return Where::outside;
  if (s < open_width()) return Where::open;
  if (s < open_width() + relaxation_length()) return Where::relaxation;
  return Where::fluid;
}

double OpenEndGeometry::alpha(double x) const {
  const double s = xi(x) - open_width();  // distance into the relaxation zone
  const double L = relaxation_length();
  if (s <= 0.0) return 0.0;
  if (s >= L) return 1.0;
  const double chi = (L - s) / L;  // |x - x_fluid| / L_r
  return 1.0 - (std::exp(std::pow(chi, beta)) - 1.0) / (std::exp(1.0) - 1.0);  // (P20)
}

OpenEnd::OpenEnd(OpenEndGeometry geo, const OpenBoundarySettings& s,
                 std::function<double(double)> bed, const FarField& far)
    : geo_(geo), s_(s), bed_(std::move(bed)), far_(far) {
  if (geo_.side != 1 && geo_.side != -1) throw std::invalid_argument("OpenEnd: side must be +-1");
  if (!(geo_.open_width() > 0.0) || !(geo_.relaxation_length() > 0.0))
    throw std::invalid_argument("OpenEnd: the open zone and the relaxation zone need positive widths");
  z_bed_outer_ = bed_(geo_.x_outer);
  z_bed_open_ = bed_(geo_.x_open);
  const long n = std::max(1L, static_cast<long>(std::ceil((s_.z_top - z_bed_outer_) / s_.dx)));
  m_s_.assign(static_cast<std::size_t>(n), 0.0);
  // alpha_r tabulated across the relaxation zone (P20 costs a pow and an exp; the blend
  // asks for it at every relaxation particle every step); linear interpolation error
  // below 2e-8 at 16384 intervals (h^2/8 max alpha'', alpha'' <= 33 per unit chi^2)
  alpha_table_.resize(kAlphaTable + 1);
  for (int k = 0; k <= kAlphaTable; ++k)
    alpha_table_[k] = geo_.alpha(geo_.x_open + geo_.side * geo_.relaxation_length() * k / kAlphaTable);
}

double OpenEnd::alpha(double x) const {
  const double s = (geo_.xi(x) - geo_.open_width()) / geo_.relaxation_length() * kAlphaTable;
  if (s <= 0.0) return 0.0;
  if (s >= kAlphaTable) return 1.0;
  const int k = static_cast<int>(s);
  const double f = s - k;
  return (1.0 - f) * alpha_table_[k] + f * alpha_table_[k + 1];
}

double OpenEnd::rho_at(double z, double eta) const {
  return s_.fluid.hydrostatic_density(std::max(0.0, eta - z));
}

// Open particles move with the far field's velocity, (u^F, w^F) at mid-step (docs/theory.md).
// Horizontally that is the paper's u_x^F. Vertically the paper is ambiguous. The
// MLS-reconstructed w would move the open columns with the relaxation side's noise and
// feed it back; no vertical motion would keep the open zone from following the waves'
// surface, so that particles pile up in it (docs/theory.md). The far field's w is smooth,
// zero in still water, and carries the open particles with the wave's orbital motion.
void OpenEnd::advect_open(sph::Particles& P, double t, double dt) const {
  const std::size_t n = P.size();
  const double tm = t - 0.5 * dt;
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::open || !claims(P.x[i])) continue;
    const waves::Velocity v = far_.velocity(P.x[i], P.z[i], tm);
    P.x[i] += dt * v.u;
    P.z[i] += dt * v.w;
  }
}

void OpenEnd::classify(sph::Particles& P, Changes& ch, OpenBoundaryLedger& L) {
  using W = OpenEndGeometry::Where;
  const double reach = geo_.open_width() + geo_.relaxation_length() + 4.0 * s_.dx;
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] == Kind::ghost || P.kind[i] == Kind::halo) continue;  // (a halo copy: its owner's)
    switch (geo_.where(P.x[i])) {
      case W::outside:
        if (!ch.marked[i]) {
          if (s_.inflow == OpenBoundarySettings::Inflow::segments)
            give_to_segments(P.z[i], P.m[i]);  // (P16-P19)
          ch.mark(i);
          ++L.removed_outside;
        }
        break;
      case W::open: P.kind[i] = Kind::open; break;
      case W::relaxation: P.kind[i] = Kind::relaxation; break;
      case W::fluid:
        // back to fluid once past x_fluid (only near this end: another end has its own zones)
        if (P.kind[i] != Kind::fluid && geo_.xi(P.x[i]) < reach) P.kind[i] = Kind::fluid;
        break;
    }
  }
}

OpenBoundaries::OpenBoundaries(const OpenBoundarySettings& s, std::function<double(double)> bed,
                               std::shared_ptr<const FarField> far)
    : s_(s), bed_(std::move(bed)), far_(std::move(far)), seen_(far_) {
  if (!far_) throw std::invalid_argument("OpenBoundaries: no far field");
}

void OpenBoundaries::enable_return_current(double window) {
  if (!ends_.empty()) throw std::logic_error("OpenBoundaries: the return current comes before the ends");
  return_current_ = std::make_unique<ReturnCurrent>(window);
  seen_ = std::make_shared<ReturnCurrentFarField>(far_, *return_current_);
}

void OpenBoundaries::add_end(const OpenEndGeometry& geo) {
  if (return_current_) return_current_->add_end({geo.side, geo.x_outer, bed_(geo.x_outer)});
  ends_.push_back(std::make_unique<OpenEnd>(geo, s_, bed_, *seen_));
  end_net_.push_back(0.0);
}

std::size_t OpenBoundaries::end_of(double x) const {
  std::size_t best = 0;
  for (std::size_t k = 1; k < ends_.size(); ++k)
    if (std::abs(x - ends_[k]->geometry().x_outer) < std::abs(x - ends_[best]->geometry().x_outer))
      best = k;
  return best;
}

std::vector<EndInflow> OpenBoundaries::far_inflow_per_end(double t) const {
  std::vector<EndInflow> q;
  for (const auto& e : ends_) {
    const OpenEndGeometry& g = e->geometry();
    q.push_back(end_inflow(*far_, g.side, g.x_outer, bed_(g.x_outer), t));
  }
  return q;
}

void OpenBoundaries::classify_initial(sph::Particles& P) {
  OpenEnd::Changes& ch = changes_;
  ch.reset(P.size());
  OpenBoundaryLedger scratch;
  for (auto& e : ends_) e->classify(P, ch, scratch);
  if (!ch.remove.empty())
    throw std::logic_error("OpenBoundaries: initial particles outside the open boundary");
}

void OpenBoundaries::apply(sph::Particles& P, const sph::CellList& cells, const sph::Kernel& K,
                           double t, double dt) {
  ScopedTimer T(timer_);
  OpenEnd::Changes& ch = changes_;
  ch.reset(P.size());
  if (return_current_) return_current_->advance(*far_, t, dt);      // the far field's mean inflow
  const auto tag = [&ch](std::size_t from, int group) {
    for (std::size_t k = from; k < ch.add.size(); ++k) ch.add[k].group = group;
  };
  const int ends = static_cast<int>(ends_.size());
  for (auto& e : ends_) e->advect_open(P, t, dt);                   // 0.
  for (auto& e : ends_) e->classify(P, ch, ledger_);                // 1.
  for (int k = 0; k < ends; ++k) {                                  // 2.
    const std::size_t from = ch.add.size();
    ends_[k]->relax(P, t, dt, ch, ledger_);
    tag(from, k);
  }
  for (auto& e : ends_) e->set_open(P, cells, K, t, ledger_);       // 3.
  for (int k = 0; k < ends; ++k) {                                  // 4.
    const std::size_t from = ch.add.size();
    ends_[k]->mass_flux(P, t, dt, ch, ledger_);
    tag(from, ends + k);
  }
  // apply: removals first (indices refer to the arrays as they are), then additions
  for (std::size_t i : ch.remove) {
    ledger_.mass_out += P.m[i];
    end_net_[end_of(P.x[i])] -= P.m[i];
  }
  P.remove_in_place(ch.remove);
  // the new particles' ids in the order one rank hands them out: by phase and end (the
  // groups), within a group the lower ranks' first (their columns and rows come first)
  const auto groups = static_cast<std::size_t>(2 * ends);
  std::vector<double>& count = group_count_;
  count.assign(groups, 0.0);
  for (const auto& a : ch.add) count[static_cast<std::size_t>(a.group)] += 1.0;
  int me = 0, ranks = 1;
  std::vector<double>& all = group_count_all_;  // every rank's counts, rank after rank
  if (comm_ && comm_->size() > 1)
    all = comm_->gather(count), me = comm_->rank(), ranks = comm_->size();
  else
    all.assign(count.begin(), count.end());
  std::vector<std::int64_t>& next = group_next_;
  next.assign(groups, 0);
  std::int64_t total = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    for (int r = 0; r < ranks; ++r) {
      if (r == me) next[g] = total;
      total += static_cast<std::int64_t>(all[static_cast<std::size_t>(r) * groups + g]);
    }
  }
  for (const auto& a : ch.add) {
    const std::int64_t id = P.next_id + next[static_cast<std::size_t>(a.group)]++;
    P.append(a.x, a.z, a.u, a.w, a.rho, s_.fluid.pressure(a.rho), a.m, a.kind, 0, id);
    ledger_.mass_in += a.m;
    end_net_[end_of(a.x)] += a.m;
  }
  P.next_id += total;
}

OpenBoundaryLedger OpenBoundaries::ledger() const {
  if (!comm_) return ledger_;
  OpenBoundaryLedger L = ledger_;
  double v[11] = {L.mass_in, L.mass_out, L.surface_mass_in, L.surface_mass_out, double(L.injected),
                  double(L.removed_segment), double(L.removed_outside), double(L.surface_added),
                  double(L.surface_removed), double(L.mls_fallbacks), 0.0};
  comm_->sum(v, 10);
  L.mass_in = v[0], L.mass_out = v[1], L.surface_mass_in = v[2], L.surface_mass_out = v[3];
  L.injected = std::llround(v[4]), L.removed_segment = std::llround(v[5]);
  L.removed_outside = std::llround(v[6]), L.surface_added = std::llround(v[7]);
  L.surface_removed = std::llround(v[8]), L.mls_fallbacks = std::llround(v[9]);
  return L;
}

std::vector<double> OpenBoundaries::net_inflow_per_end() const {
  std::vector<double> v = end_net_;
  if (comm_) comm_->sum(v.data(), static_cast<int>(v.size()));
  return v;
}

void OpenBoundaries::serialize(Archive& a) {
  a.section("coupling.open_boundaries");
  a.expect(static_cast<std::uint64_t>(ends_.size()), "the open ends");
  a(ledger_.mass_in), a(ledger_.mass_out), a(ledger_.injected), a(ledger_.removed_segment);
  a(ledger_.removed_outside), a(ledger_.surface_added), a(ledger_.surface_removed);
  a(ledger_.mls_fallbacks), a(ledger_.surface_mass_in), a(ledger_.surface_mass_out);
  a(end_net_), a(timer_);
  for (auto& e : ends_) a(*e);
  bool current = return_current_ != nullptr;
  a(current);
  if (current != (return_current_ != nullptr))
    throw ArchiveError("checkpoint: coupling.return_current differs from the case's");
  if (current) a(*return_current_);
}

}  // namespace hywave::coupling

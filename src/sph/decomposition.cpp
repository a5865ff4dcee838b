#include "sph/decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sph/solver.hpp"

namespace hywave::sph {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// doubles per particle: a migrant (state and derivatives), a halo copy (state), a refresh
constexpr std::size_t kMigrant = 13, kCopy = 10, kRefresh = 6;

// Removes the sorted indices from a per-particle array (a stable compaction, as
// Particles::remove_in_place)
void compact(std::vector<double>& a, const std::vector<std::size_t>& sorted) {
  std::size_t k = 0, next = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (next < sorted.size() && sorted[next] == i) {
      ++next;
      continue;
    }
    a[k++] = a[i];
  }
  a.resize(k);
}

void pack_state(const Particles& P, std::size_t i, std::vector<double>& b) {
  b.insert(b.end(), {P.x[i], P.z[i], P.u[i], P.w[i], P.rho[i], P.p[i], P.m[i],
                     static_cast<double>(P.kind[i]), static_cast<double>(P.free_surface[i]),
                     static_cast<double>(P.id[i])});
}

std::size_t unpack_state(Particles& P, const double* b, Kind kind) {
  return P.append(b[0], b[1], b[2], b[3], b[4], b[5], b[6], kind, static_cast<std::uint8_t>(b[8]),
                  static_cast<std::int64_t>(b[9]));
}

}  // namespace

StripDecomposition::StripDecomposition(const Communicator& comm, DecompositionConfig config)
    : comm_(comm), cfg_(config) {
  if (!(cfg_.x_max > cfg_.x_min) || !(cfg_.halo > 0.0) || !(cfg_.bin > 0.0) || cfg_.balance_every < 0 ||
      !(cfg_.balance_relaxation > 0.0 && cfg_.balance_relaxation <= 1.0))
    throw std::invalid_argument("StripDecomposition: needs x_max > x_min, halo > 0, bin > 0, "
                                "balance_every >= 0, 0 < balance_relaxation <= 1");
  // the intervals to keep out of, sorted and merged
  std::sort(cfg_.keep_out.begin(), cfg_.keep_out.end());
  std::vector<std::array<double, 2>> merged;
  for (const auto& k : cfg_.keep_out) {
    if (!merged.empty() && k[0] <= merged.back()[1])
      merged.back()[1] = std::max(merged.back()[1], k[1]);
    else
      merged.push_back(k);
  }
  cfg_.keep_out = merged;
  const auto n = static_cast<std::size_t>(comm_.size());
  cuts_.assign(n + 1, 0.0);
  cuts_.front() = -kInf;
  cuts_.back() = kInf;
  send_idx_.resize(n), recv_idx_.resize(n), send_buf_.resize(n), recv_buf_.resize(n);
}

int StripDecomposition::owner(double x) const {
  // the first interior cut above x
  const auto it = std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, x);
  return static_cast<int>(it - (cuts_.begin() + 1));
}

std::size_t StripDecomposition::halo_count() const {
  std::size_t n = 0;
  for (const auto& r : recv_idx_) n += r.size();
  return n;
}

void StripDecomposition::distribute(Solver& s) {
  Particles& P = s.particles();
  // the cuts at equal counts of water (every rank holds the same start state)
  std::vector<double> xs;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (owned_water(P.kind[i])) xs.push_back(P.x[i]);
  std::sort(xs.begin(), xs.end());
  const int n = comm_.size();
  for (int k = 1; k < n; ++k) {
    const double c = xs.empty() ? cfg_.x_min + (cfg_.x_max - cfg_.x_min) * k / n
                                : xs[std::min(xs.size() - 1, xs.size() * static_cast<std::size_t>(k) / n)];
    cuts_[k] = std::clamp(c, cfg_.x_min, cfg_.x_max);
  }
  keep_cuts_out();
  // the ghosts' ids
  ghost_id_.clear();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::ghost) ghost_id_.push_back(P.id[i]);
  std::sort(ghost_id_.begin(), ghost_id_.end());
  // this rank's water and ghosts; the halos
  s.edit_with_derivatives([&](Particles& Q, Derivatives& D) {
    const bool carry = D.du.size() == Q.size();
    std::vector<std::size_t> gone;
    for (std::size_t i = 0; i < Q.size(); ++i)
      if ((owned_water(Q.kind[i]) && !owns(Q.x[i])) || (Q.kind[i] == Kind::ghost && !near_strip(Q.x[i])))
        gone.push_back(i);
    if (carry) compact(D.du, gone), compact(D.dw, gone), compact(D.drho, gone);
    Q.remove_in_place(gone);
    cuts_moved_ = false;
    form_halo(Q, D.du, D.dw, D.drho, carry);
  });
}

// The halos: each owned particle within `halo` of another strip goes there as a copy
void StripDecomposition::form_halo(Particles& P, std::vector<double>& du, std::vector<double>& dw,
                                   std::vector<double>& drho, bool carry) {
  const int n = comm_.size(), me = comm_.rank();
  for (int q = 0; q < n; ++q) send_idx_[q].clear(), send_buf_[q].clear();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!owned_water(P.kind[i])) continue;
    const double x = P.x[i];
    // the strips whose halo reaches x: the owner's neighbours within `halo`
    const int lo = owner(x - cfg_.halo), hi = owner(x + cfg_.halo);
    for (int q = lo; q <= hi; ++q) {
      if (q == me) continue;
      send_idx_[q].push_back(i);
      pack_state(P, i, send_buf_[q]);
    }
  }
  std::vector<std::vector<double>> in;
  comm_.all_to_all(send_buf_, in);
  for (int q = 0; q < n; ++q) {
    stats_.exchange_bytes += 8.0 * static_cast<double>(q == me ? 0 : send_buf_[q].size());
    recv_idx_[q].clear();
    if (q == me) continue;
    const std::vector<double>& b = in[q];
    for (std::size_t k = 0; k + kCopy <= b.size(); k += kCopy) {
      recv_idx_[q].push_back(unpack_state(P, &b[k], Kind::halo));
      if (carry) du.push_back(0.0), dw.push_back(0.0), drho.push_back(0.0);
    }
  }
  stats_.halo_sum += static_cast<std::int64_t>(halo_count());
}

// After the cuts moved: the ghosts within `halo` of the strip, no others. The ones this
// rank lacks come from their owners with their state (the last update's: the volume m/rho
// the next configuration reads is then the one rank's, to the bit).
void StripDecomposition::select_ghosts(Particles& P, std::vector<double>& du, std::vector<double>& dw,
                                       std::vector<double>& drho, bool carry) {
  const int n = comm_.size(), me = comm_.rank();
  const auto wall_ghost = [&](std::size_t i) {
    return P.kind[i] == Kind::ghost && std::binary_search(ghost_id_.begin(), ghost_id_.end(), P.id[i]);
  };
  std::vector<std::vector<double>> out(static_cast<std::size_t>(n)), in;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!wall_ghost(i) || owner(P.x[i]) != me) continue;
    for (int q = 0; q < n; ++q)
      if (q != me && P.x[i] >= cuts_[q] - cfg_.halo && P.x[i] < cuts_[q + 1] + cfg_.halo) pack_state(P, i, out[q]);
  }
  comm_.all_to_all(out, in);
  std::vector<std::int64_t> held;
  std::vector<std::size_t> gone;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!wall_ghost(i)) continue;
    if (near_strip(P.x[i]))
      held.push_back(P.id[i]);
    else
      gone.push_back(i);
  }
  std::sort(held.begin(), held.end());
  if (carry) compact(du, gone), compact(dw, gone), compact(drho, gone);
  P.remove_in_place(gone);
  for (int q = 0; q < n; ++q) {
    if (q == me) continue;
    stats_.exchange_bytes += 8.0 * static_cast<double>(out[q].size());
    const std::vector<double>& b = in[q];
    for (std::size_t k = 0; k + kCopy <= b.size(); k += kCopy) {
      if (std::binary_search(held.begin(), held.end(), static_cast<std::int64_t>(b[k + 9]))) continue;
      unpack_state(P, &b[k], Kind::ghost);
      if (carry) du.push_back(0.0), dw.push_back(0.0), drho.push_back(0.0);
    }
  }
}

void StripDecomposition::exchange(Solver& s) {
  if (comm_.size() == 1) return;
  const int n = comm_.size(), me = comm_.rank();
  s.edit_with_derivatives([&](Particles& P, Derivatives& D) {
    const bool carry = D.du.size() == P.size() && D.dw.size() == P.size() && D.drho.size() == P.size();
    // the halo copies go; the water that left the strip goes to its owner
    std::vector<std::vector<double>> out(static_cast<std::size_t>(n));
    std::vector<std::size_t> gone;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] == Kind::halo) {
        gone.push_back(i);
        continue;
      }
      if (!owned_water(P.kind[i])) continue;
      const int q = owner(P.x[i]);
      if (q == me) continue;
      gone.push_back(i);
      pack_state(P, i, out[q]);
      out[q].insert(out[q].end(), {carry ? D.du[i] : 0.0, carry ? D.dw[i] : 0.0, carry ? D.drho[i] : 0.0});
      ++stats_.migrated;
    }
    for (int q = 0; q < n; ++q) stats_.exchange_bytes += 8.0 * static_cast<double>(out[q].size());
    if (carry) compact(D.du, gone), compact(D.dw, gone), compact(D.drho, gone);
    P.remove_in_place(gone);
    std::vector<std::vector<double>> in;
    comm_.all_to_all(out, in);
    for (int q = 0; q < n; ++q) {
      if (q == me) continue;
      const std::vector<double>& b = in[q];
      for (std::size_t k = 0; k + kMigrant <= b.size(); k += kMigrant) {
        unpack_state(P, &b[k], static_cast<Kind>(static_cast<int>(b[k + 7])));
        if (carry) D.du.push_back(b[k + 10]), D.dw.push_back(b[k + 11]), D.drho.push_back(b[k + 12]);
      }
    }
    if (cuts_moved_) select_ghosts(P, D.du, D.dw, D.drho, carry);
    cuts_moved_ = false;
    form_halo(P, D.du, D.dw, D.drho, carry);
  });
  ++stats_.exchanges;
}

void StripDecomposition::refresh(Particles& P) {
  if (comm_.size() == 1) return;
  const int n = comm_.size();
  double bytes = 0.0;
  for (int q = 0; q < n; ++q) {
    std::vector<double>& b = send_buf_[q];
    b.resize(kRefresh * send_idx_[q].size());
    double* o = b.data();
    for (std::size_t i : send_idx_[q]) {
      *o++ = P.x[i], *o++ = P.z[i], *o++ = P.u[i], *o++ = P.w[i], *o++ = P.rho[i], *o++ = P.p[i];
    }
    bytes += 8.0 * static_cast<double>(b.size());
    recv_buf_[q].resize(kRefresh * recv_idx_[q].size());
  }
  stats_.messages += comm_.exchange(send_buf_, recv_buf_);
  for (int q = 0; q < n; ++q) {
    if (q == comm_.rank()) continue;
    const double* b = recv_buf_[q].data();
    for (std::size_t i : recv_idx_[q]) {
      P.x[i] = b[0], P.z[i] = b[1], P.u[i] = b[2], P.w[i] = b[3], P.rho[i] = b[4], P.p[i] = b[5];
      b += kRefresh;
    }
  }
  stats_.refresh_bytes += bytes;
  ++stats_.refreshes;
}

void StripDecomposition::permuted(const std::vector<std::size_t>& perm) {
  inverse_.resize(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) inverse_[perm[k]] = k;
  for (auto* lists : {&send_idx_, &recv_idx_})
    for (auto& l : *lists)
      for (std::size_t& i : l) i = inverse_[i];
}

void StripDecomposition::balance(double t, double work_seconds, const Particles& P) {
  work_ += work_seconds;
  ++steps_;
  if (comm_.size() == 1 || cfg_.balance_every <= 0 || steps_ % cfg_.balance_every != 0) return;
  double owned = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) owned += owned_water(P.kind[i]);
  const std::vector<double> work = comm_.gather(work_), count = comm_.gather(owned);
  const double cost = owned > 0 ? work_ / owned : 0.0;  // this rank's seconds per particle
  // the particles along x, each weighted by its rank's cost
  const auto nb = static_cast<std::size_t>(std::ceil((cfg_.x_max - cfg_.x_min) / cfg_.bin));
  std::vector<double> hist(std::max<std::size_t>(nb, 1), 0.0);
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!owned_water(P.kind[i])) continue;
    const double f = (P.x[i] - cfg_.x_min) / cfg_.bin;
    const auto b = static_cast<std::size_t>(std::clamp(f, 0.0, static_cast<double>(hist.size() - 1)));
    hist[b] += cost;
  }
  comm_.sum(hist.data(), static_cast<int>(hist.size()));
  double total = 0.0;
  for (double h : hist) total += h;
  const int n = comm_.size();
  if (total > 0.0) {
    // the balanced cuts: where the cumulative cost reaches k / n of the total (linear in a bin)
    std::vector<double> target(static_cast<std::size_t>(n + 1), 0.0);
    double cum = 0.0;
    int k = 1;
    for (std::size_t b = 0; b < hist.size() && k < n; ++b) {
      while (k < n && cum + hist[b] >= total * k / n) {
        const double frac = hist[b] > 0 ? (total * k / n - cum) / hist[b] : 0.0;
        target[k++] = cfg_.x_min + (static_cast<double>(b) + frac) * cfg_.bin;
      }
      cum += hist[b];
    }
    for (; k < n; ++k) target[k] = cfg_.x_max;
    // move part of the way (at most half a halo), keeping every strip at least one halo wide
    for (int c = 1; c < n; ++c)
      cuts_[c] += std::clamp(cfg_.balance_relaxation * (target[c] - cuts_[c]), -0.5 * cfg_.halo, 0.5 * cfg_.halo);
    for (int c = 1; c < n; ++c) {
      const double lo = c == 1 ? cfg_.x_min : cuts_[c - 1];
      cuts_[c] = std::max(cuts_[c], lo + cfg_.halo);
    }
    for (int c = n - 1; c >= 1; --c) {
      const double hi = c == n - 1 ? cfg_.x_max : cuts_[c + 1];
      cuts_[c] = std::min(cuts_[c], hi - cfg_.halo);
    }
    keep_cuts_out();
    cuts_moved_ = true;
  }
  history_.push_back({t, cuts_, work, count});
  ++stats_.balancings;
  work_ = 0.0;
}

void StripDecomposition::keep_cuts_out() {
  for (std::size_t c = 1; c + 1 < cuts_.size(); ++c)
    for (const auto& k : cfg_.keep_out)
      if (cuts_[c] > k[0] && cuts_[c] < k[1])
        cuts_[c] = cuts_[c] - k[0] < k[1] - cuts_[c] ? k[0] : k[1];
  for (std::size_t c = 2; c + 1 < cuts_.size(); ++c) cuts_[c] = std::max(cuts_[c], cuts_[c - 1]);
}

void StripDecomposition::serialize(Archive& a) {
  a.section("sph.decomposition");
  a.expect(static_cast<std::int32_t>(comm_.size()), "the number of MPI ranks (resume on the same N)");
  a.expect(static_cast<std::int32_t>(comm_.rank()), "this rank");
  a(cuts_), a(cuts_moved_), a(send_idx_), a(recv_idx_), a(work_), a(steps_), a(stats_);
  std::int64_t records = static_cast<std::int64_t>(history_.size());
  a(records);
  if (a.loading()) history_.resize(static_cast<std::size_t>(records));
  for (auto& r : history_) a(r.t), a(r.cuts), a(r.work), a(r.particles);
}

}  // namespace hywave::sph

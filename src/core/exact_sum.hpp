#pragma once
// A sum of doubles that does not depend on the order of its terms: each term rounded to a
// multiple of 2^-70 and accumulated exactly in a 128-bit integer (range about +-1.4e17).
// The strips of an MPI run and the particles' order then give the one-rank run's sum to
// the bit. Terms of magnitude below 2^-70 (8.5e-22) are lost; each term's rounding is at
// most that.
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/communicator.hpp"

namespace hywave {

class ExactSum {
 public:
  static constexpr int kFractionBits = 70;
  void add(double v) {
    const double x = std::ldexp(v, kFractionBits);
    if (!(std::abs(x) < 0x1p126)) throw std::range_error("ExactSum: a term out of range (or not finite)");
    acc_ += static_cast<__int128>(std::nearbyint(x));
  }
  void merge(const ExactSum& o) { acc_ += o.acc_; }  // another part's terms (exact)
  double value() const { return std::ldexp(static_cast<double>(acc_), -kFractionBits); }
  // The sums of every rank, in place of each rank's own: exact, as three 43-bit limbs
  // summed as integers (no carry lost for fewer than 2^20 ranks).
  static void sum_over_ranks(ExactSum* s, int n, const Communicator& comm) {
    if (comm.size() == 1) return;
    std::int64_t limbs[3 * 8];
    if (n > 8) throw std::invalid_argument("ExactSum::sum_over_ranks: at most 8 sums at once");
    constexpr __int128 mask = (static_cast<__int128>(1) << 43) - 1;
    for (int k = 0; k < n; ++k) {
      const __int128 a = s[k].acc_;
      limbs[3 * k] = static_cast<std::int64_t>(a & mask);
      limbs[3 * k + 1] = static_cast<std::int64_t>((a >> 43) & mask);
      limbs[3 * k + 2] = static_cast<std::int64_t>(a >> 86);  // arithmetic: keeps the sign
    }
    comm.sum(limbs, 3 * n);
    for (int k = 0; k < n; ++k)
      s[k].acc_ = static_cast<__int128>(limbs[3 * k]) + (static_cast<__int128>(limbs[3 * k + 1]) << 43) +
                  (static_cast<__int128>(limbs[3 * k + 2]) * (static_cast<__int128>(1) << 86));
  }

 private:
  __int128 acc_ = 0;
};

}  // namespace hywave

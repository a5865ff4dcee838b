#pragma once
// exp(-s) for s >= 0, branch-free and inline so that the Gaussian kernel's pair loops
// vectorise: std::exp is a library call (and sets errno), which kept those loops scalar
// and took 36 % of a Gaussian SPH run (perf, open_regular_short.yaml).
//   exp(-s) = 2^k e^r,  k = round(-s / ln 2),  r = -s - k ln 2 (Cody-Waite: ln 2 in two
//   parts, k ln2_hi exact), |r| <= ln 2 / 2;  e^r by its Taylor polynomial of degree 13
//   (remainder |r|^14 / 14! < 5e-18, below half an ulp); 2^k written into the exponent.
// Within 2 ulp of std::exp over s in [0, 708] (tests/test_sph_core.cpp); s > 708 gives
// exp(-708) (about 3e-308, where the Gaussian is long cut off).
#include <algorithm>
#include <bit>
#include <cstdint>

namespace hywave::sph {

inline double exp_neg(double s) {
  constexpr double log2e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // 32 bits: k ln2_hi is exact
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double shifter = 0x1.8p52;  // adding it rounds to an integer in the low bits
  const double y = -std::min(s, 708.0);
  const double t = y * log2e + shifter;
  const double k = t - shifter;
  const double r = (y - k * ln2_hi) - k * ln2_lo;
  double p = 1.0 / 6227020800.0;  // 1/13!
  p = p * r + 1.0 / 479001600.0;
  p = p * r + 1.0 / 39916800.0;
  p = p * r + 1.0 / 3628800.0;
  p = p * r + 1.0 / 362880.0;
  p = p * r + 1.0 / 40320.0;
  p = p * r + 1.0 / 5040.0;
  p = p * r + 1.0 / 720.0;
  p = p * r + 1.0 / 120.0;
  p = p * r + 1.0 / 24.0;
  p = p * r + 1.0 / 6.0;
  p = p * r + 0.5;
  p = p * r + 1.0;
  p = p * r + 1.0;
  const std::int64_t ki = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(shifter);
  const double two_k = std::bit_cast<double>(static_cast<std::uint64_t>(ki + 1023) << 52);
  return p * two_k;
}

}  // namespace hywave::sph

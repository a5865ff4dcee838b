// core/exact_sum.hpp: a sum that does not depend on the order of its terms, so that the
// strips of an MPI run give the one-rank run's energies and masses to the bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/exact_sum.hpp"

using hywave::ExactSum;

TEST(ExactSum, AnyOrderAndAnySplitGiveTheSameBits) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(20000);
  for (auto& x : v) x = std::ldexp(u(gen), static_cast<int>(gen() % 60) - 30);  // 1e-9 to 1e9
  ExactSum a;
  long double ref = 0.0L;
  for (double x : v) a.add(x), ref += x;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(v.begin(), v.end(), gen);
    // as strips would: two partial sums, their accumulators added
    ExactSum p, q;
    for (std::size_t i = 0; i < v.size(); ++i) (i < v.size() / 3 ? p : q).add(v[i]);
    ExactSum b;
    for (double x : v) b.add(x);
    EXPECT_EQ(a.value(), b.value());
    p.merge(q);
    EXPECT_EQ(a.value(), p.value());
  }
  // the plain double sum of shuffled terms differs from run to run; the exact one is the
  // correctly rounded sum to within one rounding of the terms
  EXPECT_NEAR(a.value(), static_cast<double>(ref), 1e-12 * std::abs(static_cast<double>(ref)) + 1e-15);
}

TEST(ExactSum, KeepsSmallTermsBesideLargeOnes) {
  ExactSum s;
  s.add(1e12);
  for (int i = 0; i < 1000; ++i) s.add(1e-6);
  s.add(-1e12);
  EXPECT_NEAR(s.value(), 1e-3, 1e-15);  // the double sum gives 0 or 1.2e-4 here
  EXPECT_THROW(s.add(1e30), std::range_error);
  EXPECT_THROW(s.add(std::nan("")), std::range_error);
}

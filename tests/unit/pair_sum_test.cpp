// pair_reduce()/pair_sums(): the interleaved partial sums the vectorised pair loops use.
#include "armando/pair_sum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace armando {
namespace {

TEST(PairSum, SumsAndMaximaOfEveryLengthIncludingTails) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t n = 0; n <= 41; ++n) {
    std::vector<double> a(n), b(n);
    for (std::size_t k = 0; k < n; ++k) {
      a[k] = u(rng);
      b[k] = 1e3 * u(rng);
    }
    const auto s = pair_reduce<2, 1>(n, [&](std::size_t k, double(&t)[3]) {
      t[0] = a[k];
      t[1] = a[k] * b[k];
      t[2] = b[k];
    });
    long double sa = 0, sab = 0;
    double mb = 0.0;  // maxima start at zero
    for (std::size_t k = 0; k < n; ++k) {
      sa += a[k];
      sab += static_cast<long double>(a[k]) * b[k];
      mb = std::max(mb, b[k]);
    }
    double abs_a = 0, abs_ab = 0;
    for (std::size_t k = 0; k < n; ++k) {
      abs_a += std::abs(a[k]);
      abs_ab += std::abs(a[k] * b[k]);
    }
    EXPECT_NEAR(s[0], static_cast<double>(sa), 1e-15 * (abs_a + 1e-300)) << n;
    EXPECT_NEAR(s[1], static_cast<double>(sab), 1e-15 * (abs_ab + 1e-300)) << n;
    EXPECT_EQ(s[2], mb) << n;  // a maximum is exact
    // The same block gives the same bits every time (no dependence on anything else).
    const auto again = pair_sums<1>(n, [&](std::size_t k, double(&t)[1]) { t[0] = a[k]; });
    EXPECT_EQ(again[0], s[0]) << n;
  }
}

TEST(PairSum, ExactForIntegersAndEachPairCountedOnce) {
  // Integer-valued terms add exactly in any order: the sum of 0..n-1 and the count n.
  for (std::size_t n : {0u, 1u, 7u, 8u, 9u, 16u, 100u, 1001u}) {
    const auto s = pair_sums<2>(n, [](std::size_t k, double(&t)[2]) {
      t[0] = static_cast<double>(k);
      t[1] = 1.0;
    });
    EXPECT_EQ(s[0], static_cast<double>(n * (n ? n - 1 : 0) / 2)) << n;
    EXPECT_EQ(s[1], static_cast<double>(n)) << n;
  }
}

}  // namespace
}  // namespace armando

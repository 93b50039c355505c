// The linked-list grid's range filter: its vector form (AVX-512, when compiled in) keeps
// exactly the candidates the scalar form keeps, in the same order, for every range length
// (vector tails included), variable h, and the particle's own slot inside the range.
#include "../../plugins/nnps/range_filter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace armando::nnps {
namespace {

TEST(RangeFilter, VectorAndScalarFormsKeepTheSameCandidates) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 200;
  std::vector<double> x(n), y(n), z(n), h(n);
  std::vector<Index> index(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = u(rng);
    y[k] = u(rng);
    z[k] = u(rng);
    h[k] = k % 3 == 0 ? 0.2 : 0.1 + 0.2 * u(rng);
    index[k] = static_cast<Index>(1000 + 7 * k);
  }
  std::size_t kept_total = 0;
  for (std::uint32_t self : {0u, 5u, 77u}) {
    for (std::uint32_t lo = 0; lo < 20; lo += 3) {
      for (std::uint32_t len = 0; len <= 40; ++len) {
        const std::uint32_t hi_end = lo + len;
        RangeQuery q{x.data(), y.data(), z.data(), h.data(), index.data(),
                     x[self],  y[self],  z[self],  h[self],  1.0,          self};
        std::vector<Index> ja(len + 8), jb(len + 8);
        std::vector<double> a[4], b[4];
        for (auto& v : a) v.assign(len + 8, 0.0);
        for (auto& v : b) v.assign(len + 8, 0.0);
        bool ua = true, ub = true;
        const std::size_t na = filter_range(
            q, lo, hi_end, {ja.data(), a[0].data(), a[1].data(), a[2].data(), a[3].data(), 0},
            ua);
        const std::size_t nb = filter_range_scalar(
            q, lo, hi_end, {jb.data(), b[0].data(), b[1].data(), b[2].data(), b[3].data(), 0},
            ub);
        ASSERT_EQ(na, nb) << "lo " << lo << " len " << len << " self " << self;
        EXPECT_EQ(ua, ub);
        std::size_t direct = 0;
        for (std::uint32_t k = lo; k < hi_end; ++k) {
          const double dx = x[self] - x[k], dy = y[self] - y[k], dz = z[self] - z[k];
          const double s = 1.0 * (h[self] + h[k]);  // half_kappa 1 (kappa = 2)
          direct += static_cast<std::size_t>(k != self && dx * dx + dy * dy + dz * dz < s * s);
        }
        EXPECT_EQ(na, direct);
        for (std::size_t e = 0; e < na; ++e) {
          EXPECT_EQ(ja[e], jb[e]);
          EXPECT_NE(ja[e], index[self]);
          for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c][e], b[c][e]);
          EXPECT_NEAR(a[3][e], b[3][e], 1e-15);
        }
        kept_total += na;
      }
    }
  }
  EXPECT_GT(kept_total, 1000u) << "the test set keeps too few candidates to mean anything";
}

}  // namespace
}  // namespace armando::nnps

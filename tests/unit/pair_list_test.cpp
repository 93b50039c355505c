// The linked-list grid's stored lists: the vector filter (AVX-512 gathers, when compiled in)
// keeps exactly the slots the scalar filter keeps, in list order, for lists of every length
// (partial chunks included) and variable h; a built list holds, in the grid's visiting order,
// exactly the slots within support + skin at build time.
#include "../../plugins/nnps/pair_list.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../../plugins/nnps/skin_guard.hpp"

namespace armando::nnps {
namespace {

TEST(PairList, VectorAndScalarFiltersKeepTheSameSlots) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 300;
  std::vector<double> x(n), y(n), z(n), h(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = u(rng);
    y[k] = u(rng);
    z[k] = u(rng);
    h[k] = k % 4 == 0 ? 0.2 : 0.1 + 0.2 * u(rng);
  }
  std::vector<std::uint32_t> list(n);
  for (std::size_t k = 0; k < n; ++k) list[k] = static_cast<std::uint32_t>((7 * k + 3) % n);
  std::size_t kept_total = 0;
  for (std::uint32_t self : {0u, 11u}) {
    const RangeQuery q{x.data(), y.data(), z.data(), h.data(), nullptr, x[self],
                       y[self],  z[self],  h[self],  1.0,      self};
    for (std::size_t len = 0; len <= 41; ++len) {
      std::vector<std::uint32_t> a(len + 8), b(len + 8);
      bool ua = true, ub = true;
      const std::size_t na = filter_list_scalar(q, list.data(), len, a.data(), ua);
      const std::size_t nb = filter_list(q, list.data(), len, b.data(), ub);
      ASSERT_EQ(na, nb) << "length " << len;
      for (std::size_t e = 0; e < na; ++e) ASSERT_EQ(a[e], b[e]) << "length " << len;
      EXPECT_EQ(ua, ub);
      // Direct check of the kept ones.
      std::size_t want = 0;
      for (std::size_t e = 0; e < len; ++e) {
        const std::uint32_t k = list[e];
        const double dx = x[self] - x[k], dy = y[self] - y[k], dz = z[self] - z[k];
        const double s = h[self] + h[k];
        want += dx * dx + dy * dy + dz * dz < s * s;
      }
      EXPECT_EQ(na, want);
      kept_total += na;
    }
  }
  EXPECT_GT(kept_total, 100u);
}

TEST(PairList, BuildKeepsSlotsWithinSupportPlusSkinInGridOrder) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet ps;
  ps.dim = 3;
  for (int k = 0; k < 800; ++k) {
    const std::size_t i = ps.add_real();
    for (int d = 0; d < 3; ++d) ps.x[d][i] = u(rng);
    ps.h[i] = 0.05 + 0.05 * u(rng);
    ps.m[i] = 1.0;
  }
  const double kappa = 2.0, skin = 0.02, hmax = max_h(ps, ps.size());
  CellGrid grid;
  grid.build(ps, ps.size(), 3, bounding_box(ps, ps.size(), 3), (kappa * hmax + skin) / 2, 100000);
  grid.sync(ps);
  const auto reach = [&](std::size_t i) { return 0.5 * kappa * (ps.h[i] + hmax) + skin; };
  const RangeQuery at{grid.sorted_x(0),
                      grid.sorted_x(1),
                      grid.sorted_x(2),
                      grid.sorted_h(),
                      grid.sorted().data(),
                      0,
                      0,
                      0,
                      0,
                      0,
                      0};
  PairList list;
  list.build(grid, at, 0.5 * kappa, skin, reach);
  ASSERT_FALSE(list.empty());
  std::size_t total = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    std::vector<std::uint32_t> want;
    const std::uint32_t self = grid.slot(i);
    grid.for_each_range(i, reach(i), [&](std::uint32_t lo, std::uint32_t hi_end) {
      for (std::uint32_t k = lo; k < hi_end; ++k) {
        const double dx = at.x[self] - at.x[k], dy = at.y[self] - at.y[k],
                     dz = at.z[self] - at.z[k];
        const double s = 0.5 * kappa * (at.h[self] + at.h[k]) + skin;
        if (k != self && dx * dx + dy * dy + dz * dz < s * s) want.push_back(k);
      }
    });
    ASSERT_EQ(list.size(i), want.size()) << "particle " << i;
    for (std::size_t e = 0; e < want.size(); ++e) ASSERT_EQ(list.slots(i)[e], want[e]);
    total += want.size();
  }
  EXPECT_GT(total, 10 * ps.size());
}

}  // namespace
}  // namespace armando::nnps

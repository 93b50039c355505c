// Counting a region's points in parallel (io/plane_chunks.hpp): each part counts its own
// chunks of planes, one sum gives them all, and the planes a part's rows lie in are found.
#include "armando/io/plane_chunks.hpp"

#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <vector>

using armando::PlaneChunks;
using armando::RowShare;

namespace {

// Points per plane, some planes empty.
std::vector<int> random_planes(std::size_t planes, unsigned seed) {
  std::mt19937 g(seed);
  std::vector<int> n(planes);
  for (auto& x : n) x = g() % 3 == 0 ? 0 : static_cast<int>(g() % 50);
  return n;
}

PlaneChunks::Count count_of(const std::vector<int>& n, std::int64_t a, std::int64_t b,
                            std::vector<int>* visits = nullptr) {
  PlaneChunks::Count c;
  for (std::int64_t p = a; p < b; ++p) {
    c.points += n[static_cast<std::size_t>(p)];
    c.overlapping += n[static_cast<std::size_t>(p)] % 2;
    if (visits != nullptr) ++(*visits)[static_cast<std::size_t>(p)];
  }
  return c;
}

// Part `part` of `parts`, whose sum over the parts adds what every other part counted (as
// the ranks' MPI_Allreduce does).
PlaneChunks part_of(const std::vector<int>& n, int part, int parts, std::vector<int>* visits) {
  const auto planes = static_cast<std::int64_t>(n.size());
  const auto own = [&](int q) {
    std::vector<double> got;
    PlaneChunks(
        planes, RowShare{q, parts},
        [&](std::int64_t a, std::int64_t b) { return count_of(n, a, b); },
        [&](std::span<double> v) { got.assign(v.begin(), v.end()); });
    return got;
  };
  return PlaneChunks(
      planes, RowShare{part, parts},
      [&](std::int64_t a, std::int64_t b) { return count_of(n, a, b, visits); },
      [&](std::span<double> v) {
        for (int q = 0; q < parts; ++q)
          if (q != part) {
            const auto o = own(q);
            for (std::size_t k = 0; k < v.size(); ++k) v[k] += o[k];
          }
      });
}

}  // namespace

TEST(PlaneChunks, PartsCountTheirOwnPlanesAndFindTheirRows) {
  for (std::size_t planes : {0u, 1u, 5u, 40u, 1000u})
    for (int parts = 1; parts <= 7; ++parts) {
      const auto n = random_planes(planes, static_cast<unsigned>(planes * 31 + parts));
      const double total = std::accumulate(n.begin(), n.end(), 0.0);
      double odd = 0;
      for (int x : n) odd += x % 2;
      std::vector<int> visits(planes, 0);
      std::size_t covered = 0;
      for (int part = 0; part < parts; ++part) {
        const PlaneChunks c = part_of(n, part, parts, &visits);
        ASSERT_EQ(c.points(), total);
        ASSERT_EQ(c.overlapping(), odd);
        // The same counts as one process counting every chunk itself.
        const PlaneChunks alone(static_cast<std::int64_t>(planes), RowShare{part, parts},
                                [&](std::int64_t a, std::int64_t b) { return count_of(n, a, b); },
                                {});
        ASSERT_EQ(alone.points(), total);
        // The part's rows: walking its planes from `before` reaches every one of them.
        const RowShare share{part, parts};
        const auto t = static_cast<std::size_t>(total);
        const std::size_t lo = share.first(t), hi = lo + share.count(t);
        const PlaneChunks::Planes p = c.planes_holding(lo, hi);
        if (hi == lo) {
          EXPECT_EQ(p.end_plane, p.first_plane);
          continue;
        }
        ASSERT_LE(p.before, lo);
        std::size_t k = p.before;
        const double ahead =
            std::accumulate(n.begin(), n.begin() + p.first_plane, 0.0);  // points before it
        ASSERT_EQ(static_cast<double>(p.before), ahead);
        for (std::int64_t q = p.first_plane; q < p.end_plane; ++q)
          k += static_cast<std::size_t>(n[static_cast<std::size_t>(q)]);
        ASSERT_GE(k, hi) << "planes " << p.first_plane << "-" << p.end_plane;
        covered += hi - lo;
      }
      EXPECT_EQ(covered, static_cast<std::size_t>(total));
      // Every plane counted once, by one part (the parts' own chunks cover the planes).
      for (std::size_t q = 0; q < planes; ++q) ASSERT_EQ(visits[q], 1) << "plane " << q;
    }
}

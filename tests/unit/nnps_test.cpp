// Neighbour search plugins, loaded by name through the registry: the cell grid must find
// exactly the pairs a direct O(N^2) distance check finds (after fill_block's exact filter),
// for random, clustered and lattice sets, variable h, 1D/2D/3D, ghosts, and between
// rebuilds while the skin covers the motion.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "armando/error.hpp"
#include "armando/neighbours.hpp"
#include "armando/plugin_loader.hpp"

namespace {

using armando::Index;
using armando::NeighbourSearch;
using armando::ParticleSet;

constexpr double kKappa = 2.0;

// A compact-support shape with kappa = 2; only its support matters for the pair sets.
class TestKernel final : public armando::Kernel {
 public:
  explicit TestKernel(int dim) : Kernel(dim) {}
  double support() const override { return kKappa; }
  double w(double q) const override { return q < 2.0 ? (2.0 - q) * (2.0 - q) * (2.0 - q) : 0.0; }
  double dw(double q) const override { return q < 2.0 ? -3.0 * (2.0 - q) * (2.0 - q) : 0.0; }
};

std::shared_ptr<NeighbourSearch> make_nnps(const std::string& name, const std::string& yaml) {
  armando::Registry& r = armando::global_registry();
  const auto& e = r.find("nnps", name);
  const auto p =
      armando::Params::from_yaml(YAML::Load(yaml), e.params, "test", "nnps '" + name + "'");
  armando::ModelContext ctx;
  return r.create<NeighbourSearch>(name, p, ctx);
}

enum class Layout { random, clustered, lattice };

// About `n` particles in the unit box of dimension dim; h gives ~30 neighbours in 3D.
ParticleSet make_set(Layout layout, int dim, std::size_t n, bool variable_h, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleSet ps;
  ps.dim = dim;
  const auto side = static_cast<std::size_t>(std::ceil(std::pow(double(n), 1.0 / dim)));
  const double dx = 1.0 / double(side);
  if (layout == Layout::lattice) {
    std::size_t total = 1;
    for (int d = 0; d < dim; ++d) total *= side;
    n = total;
  }
  std::vector<std::array<double, 3>> centres(3);
  for (auto& c : centres)
    for (int d = 0; d < 3; ++d) c[d] = d < dim ? 0.2 + 0.6 * u(rng) : 0.0;
  std::normal_distribution<double> g(0.0, 0.08);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = ps.add_real();
    std::size_t rest = k;
    for (int d = 0; d < dim; ++d) {
      double x = 0.0;
      switch (layout) {
        case Layout::random:
          x = u(rng);
          break;
        case Layout::clustered:
          x = centres[k % 3][d] + g(rng);
          break;
        case Layout::lattice:
          x = (double(rest % side) + 0.5) * dx;
          rest /= side;
          break;
      }
      ps.x[d][i] = x;
    }
    // Lattice with h = dx (2 dx in 1D): many pairs sit exactly on the support radius.
    // Blobs are denser than the box average, hence their smaller h.
    const double h0 = layout == Layout::lattice     ? (dim == 1 ? 2.0 : 1.0) * dx
                      : layout == Layout::clustered ? (dim == 1 ? 1.5 : 0.4) * dx
                                                    : 1.3 * dx;
    ps.h[i] = variable_h ? h0 * (0.5 + 1.0 * u(rng)) : h0;  // factor 3 between extremes
    ps.m[i] = 1.0;
  }
  return ps;
}

// Mirror ghosts of the particles near the plane x = 0 (as a free-slip wall would make).
void add_ghosts(ParticleSet& ps, double layer) {
  const std::size_t nr = ps.n_real;
  for (std::size_t i = 0; i < nr; ++i) {
    if (ps.x[0][i] < layer) {
      const std::size_t g = ps.add_ghost(i);
      ps.x[0][g] = -ps.x[0][i];
    }
  }
}

// Reference pair sets by a direct distance check, with fill_block's exact criterion.
std::vector<std::vector<Index>> direct_pairs(const ParticleSet& ps) {
  std::vector<std::vector<Index>> out(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double ddx = ps.x[0][i] - ps.x[0][j], ddy = ps.x[1][i] - ps.x[1][j],
                   ddz = ps.x[2][i] - ps.x[2][j];
      const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
      const double s = kKappa * (0.5 * (ps.h[i] + ps.h[j]));
      if (r2 >= s * s || j == i) continue;
      out[i].push_back(static_cast<Index>(j));
    }
  }
  return out;
}

struct Found {
  std::vector<std::vector<Index>> pairs;
  std::size_t candidates = 0;
  std::size_t duplicates = 0;
  std::size_t self = 0;
};

// Neighbours of every particle (ghosts included) through candidates() + fill_block(), and
// through the search's own neighbours() after prepare() (the path the simulation takes:
// the grid streams its cell-ordered copies). Both must give the same block, entry for entry
// up to order: same j and dx, and r, w and gradient to rounding.
Found search(NeighbourSearch& nn, const ParticleSet& ps) {
  const TestKernel k(ps.dim);
  const armando::KernelTable kt(k);
  Found f;
  f.pairs.resize(ps.size());
  std::vector<Index> cand;
  armando::NeighbourBlock block, streamed;
  armando::NeighbourScratch scratch;
  nn.prepare(ps);
  std::size_t mismatched = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    cand.clear();
    nn.candidates(ps, i, cand);
    f.candidates += cand.size();
    f.self += static_cast<std::size_t>(std::count(cand.begin(), cand.end(), Index(i)));
    std::vector<Index> sorted = cand;
    std::sort(sorted.begin(), sorted.end());
    f.duplicates += sorted.size() - static_cast<std::size_t>(
                                        std::unique(sorted.begin(), sorted.end()) - sorted.begin());
    armando::fill_block(ps, kt, i, cand, block);
    f.pairs[i].assign(block.j.begin(), block.j.begin() + static_cast<long>(block.n));
    std::sort(f.pairs[i].begin(), f.pairs[i].end());

    nn.neighbours(ps, kt, i, scratch, streamed);
    // Entries by j: the streamed block visits the candidates in the same cell order.
    std::vector<std::size_t> a(block.n), b(streamed.n);
    std::iota(a.begin(), a.end(), 0u);
    std::iota(b.begin(), b.end(), 0u);
    std::sort(a.begin(), a.end(), [&](auto x, auto y) { return block.j[x] < block.j[y]; });
    std::sort(b.begin(), b.end(), [&](auto x, auto y) { return streamed.j[x] < streamed.j[y]; });
    // Near the support edge w and g vanish: compare against the block's largest values.
    double wmax = 1e-300, gmax = 1e-300;
    for (std::size_t e = 0; e < block.n; ++e) {
      wmax = std::max(wmax, std::abs(block.w[e]));
      gmax = std::max(gmax, std::abs(block.gx[e]));
    }
    // r^2 may be summed with or without fused multiply-adds (the vector filter and the
    // scalar one are compiled apart): r and what follows agree to rounding.
    const auto entries_match = [&](std::size_t x, std::size_t y) {
      return block.j[x] == streamed.j[y] && block.dx[x] == streamed.dx[y] &&
             block.dz[x] == streamed.dz[y] &&
             std::abs(block.r[x] - streamed.r[y]) <= 1e-14 * block.r[x] &&
             std::abs(block.w[x] - streamed.w[y]) <= 1e-12 * wmax &&
             std::abs(block.gx[x] - streamed.gx[y]) <= 1e-12 * gmax;
    };
    std::size_t first_bad = 0;
    while (first_bad < std::min(a.size(), b.size()) && entries_match(a[first_bad], b[first_bad]))
      ++first_bad;
    const bool same = block.n == streamed.n && first_bad == a.size();
    if (!same && mismatched++ == 0) {
      std::ostringstream o;
      o.precision(17);
      if (first_bad < std::min(a.size(), b.size())) {
        const std::size_t x = a[first_bad], y = b[first_bad];
        o << " first difference: j " << block.j[x] << "/" << streamed.j[y] << " dx " << block.dx[x]
          << "/" << streamed.dx[y] << " r " << block.r[x] << "/" << streamed.r[y] << " w "
          << block.w[x] << "/" << streamed.w[y] << " gx " << block.gx[x] << "/" << streamed.gx[y]
          << " dz " << block.dz[x] << "/" << streamed.dz[y];
      }
      ADD_FAILURE() << "particle " << i << ": neighbours() gives " << streamed.n
                    << " entries, candidates() + fill_block() " << block.n << o.str();
    }
  }
  EXPECT_EQ(mismatched, 0u) << "particles whose neighbours() block differs";
  return f;
}

std::size_t total_pairs(const std::vector<std::vector<Index>>& p) {
  std::size_t n = 0;
  for (const auto& v : p) n += v.size();
  return n;
}

// Compare with the reference; reports the first particle that differs.
void expect_same(const std::vector<std::vector<Index>>& want, const Found& got) {
  EXPECT_EQ(got.duplicates, 0u);
  EXPECT_EQ(got.self, 0u);
  ASSERT_EQ(want.size(), got.pairs.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (want[i] != got.pairs[i] && bad++ == 0) {
      ADD_FAILURE() << "particle " << i << ": " << want[i].size() << " neighbours expected, "
                    << got.pairs[i].size() << " found";
    }
  }
  EXPECT_EQ(bad, 0u) << "particles with a wrong neighbour set";
}

using Case = std::tuple<int, Layout, bool, bool>;  // dim, layout, variable h, ghosts

class GridMatchesDirect : public ::testing::TestWithParam<Case> {};

TEST_P(GridMatchesDirect, SamePairsAsAllPairsAndDirectCheck) {
  const auto [dim, layout, variable_h, ghosts] = GetParam();
  const std::size_t n = dim == 1 ? 400 : dim == 2 ? 1200 : 2000;
  ParticleSet ps = make_set(layout, dim, n, variable_h, 17u + unsigned(dim));
  if (ghosts) {
    add_ghosts(ps, 0.15);
    ASSERT_GT(ps.ghosts(), 0u);
  }

  const auto want = direct_pairs(ps);
  ASSERT_GT(total_pairs(want), 4 * ps.size()) << "test set too sparse to mean anything";

  auto all = make_nnps("all_pairs", "{}");
  EXPECT_TRUE(all->needs_rebuild(ps, 0));
  all->build(ps, kKappa);
  EXPECT_FALSE(all->needs_rebuild(ps, 0));
  expect_same(want, search(*all, ps));

  for (int cps = 1; cps <= 3; ++cps) {
    SCOPED_TRACE("cells_per_support " + std::to_string(cps));
    auto grid = make_nnps("linked_list", "{cells_per_support: " + std::to_string(cps) + "}");
    EXPECT_TRUE(grid->needs_rebuild(ps, 0));
    grid->build(ps, kKappa);
    EXPECT_FALSE(grid->needs_rebuild(ps, 0));
    const Found f = search(*grid, ps);
    expect_same(want, f);
    EXPECT_LT(f.candidates, ps.size() * ps.size() / 2) << "the grid prunes nothing";
  }
}

INSTANTIATE_TEST_SUITE_P(Sets, GridMatchesDirect,
                         ::testing::Combine(::testing::Values(1, 2, 3),
                                            ::testing::Values(Layout::random, Layout::clustered,
                                                              Layout::lattice),
                                            ::testing::Bool(), ::testing::Bool()));

// Moves every particle (ghosts included) by `dist` in a random direction.
void jiggle(ParticleSet& ps, double dist, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < ps.size(); ++i) {
    double d[3] = {0.0, 0.0, 0.0}, norm = 0.0;
    for (int k = 0; k < ps.dim; ++k) {
      d[k] = g(rng);
      norm += d[k] * d[k];
    }
    norm = std::sqrt(norm);
    for (int k = 0; k < ps.dim; ++k) ps.x[k][i] += dist * d[k] / norm;
  }
}

class Refresh : public ::testing::TestWithParam<int> {};

TEST_P(Refresh, ExactWhileMotionWithinHalfSkinAndRebuildBeyond) {
  const int dim = GetParam();
  ParticleSet ps = make_set(Layout::random, dim, dim == 1 ? 300 : 1500, true, 5u);
  add_ghosts(ps, 0.15);
  auto grid = make_nnps("linked_list", "{refresh: 10, skin: 0.3}");
  ASSERT_TRUE(grid->needs_rebuild(ps, 0));
  grid->build(ps, kKappa);
  double hmax = 0.0;
  for (double h : ps.h) hmax = std::max(hmax, h);
  const double skin = 0.3 * hmax;

  // Everything moves 0.45 skin: no rebuild due, and the stale grid is still exact.
  const ParticleSet at_build = ps;
  jiggle(ps, 0.45 * skin, 9u);
  EXPECT_FALSE(grid->needs_rebuild(ps, 1));
  EXPECT_FALSE(grid->needs_rebuild(ps, 9));
  expect_same(direct_pairs(ps), search(*grid, ps));

  // Refresh interval reached: rebuild even without further motion.
  EXPECT_TRUE(grid->needs_rebuild(ps, 10));

  // One real particle, then one ghost, 0.55 skin from where it was built: rebuild early.
  ParticleSet moved = ps;
  moved.x[0][7] = at_build.x[0][7] + 0.55 * skin;
  moved.x[1][7] = at_build.x[1][7];
  moved.x[2][7] = at_build.x[2][7];
  EXPECT_TRUE(grid->needs_rebuild(moved, 2));
  ParticleSet ghost_moved = ps;
  const std::size_t g = ps.n_real;
  ghost_moved.x[0][g] = at_build.x[0][g] - 0.55 * skin;
  ghost_moved.x[1][g] = at_build.x[1][g];
  ghost_moved.x[2][g] = at_build.x[2][g];
  EXPECT_TRUE(grid->needs_rebuild(ghost_moved, 2));

  // After the rebuild the count starts again from the step that asked for it.
  ASSERT_TRUE(grid->needs_rebuild(moved, 3));
  grid->build(moved, kKappa);
  EXPECT_FALSE(grid->needs_rebuild(moved, 12));
  EXPECT_TRUE(grid->needs_rebuild(moved, 13));
  expect_same(direct_pairs(moved), search(*grid, moved));
}

INSTANTIATE_TEST_SUITE_P(Dims, Refresh, ::testing::Values(1, 2, 3));

TEST(LinkedList, GrowingSmoothingLengthUsesTheSkin) {
  ParticleSet ps = make_set(Layout::random, 3, 1500, true, 23u);
  auto grid = make_nnps("linked_list", "{refresh: 100, skin: 0.2}");
  grid->build(ps, kKappa);
  double hmax = 0.0;
  for (double h : ps.h) hmax = std::max(hmax, h);
  // kappa/2 * dh = 0.9 skin (h_max grows by 0.18 h_max): still exact, no rebuild.
  ParticleSet grown = ps;
  for (double& h : grown.h) h *= 1.18;
  EXPECT_FALSE(grid->needs_rebuild(grown, 1));
  expect_same(direct_pairs(grown), search(*grid, grown));
  // Beyond the skin: rebuild.
  for (double& h : grown.h) h *= 1.03;
  EXPECT_TRUE(grid->needs_rebuild(grown, 1));
}

TEST(LinkedList, ParticleCountChangeForcesRebuild) {
  ParticleSet ps = make_set(Layout::random, 2, 800, false, 3u);
  add_ghosts(ps, 0.1);
  auto grid = make_nnps("linked_list", "{refresh: 50, skin: 0.5}");
  grid->build(ps, kKappa);
  EXPECT_FALSE(grid->needs_rebuild(ps, 1));
  ParticleSet more = ps;
  more.add_ghost(3);  // one more ghost, nobody moved
  EXPECT_TRUE(grid->needs_rebuild(more, 1));
  ParticleSet fewer = ps;
  fewer.clear_ghosts();
  EXPECT_TRUE(grid->needs_rebuild(fewer, 1));
}

TEST(LinkedList, RefreshOneDefaultsToNoSkinAndRebuildsEachStep) {
  ParticleSet ps = make_set(Layout::random, 3, 1000, false, 4u);
  auto grid = make_nnps("linked_list", "{}");
  ASSERT_TRUE(grid->needs_rebuild(ps, 4));
  grid->build(ps, kKappa);
  EXPECT_FALSE(grid->needs_rebuild(ps, 4));  // same step, nothing moved
  EXPECT_TRUE(grid->needs_rebuild(ps, 5));   // next step
  ParticleSet moved = ps;
  moved.x[1][0] += 1e-9;  // no skin: any motion in the same step needs a rebuild
  EXPECT_TRUE(grid->needs_rebuild(moved, 4));
  // The guard keeps a fingerprint of the positions, not the positions (refresh 1, no skin):
  // two particles swapped, or one coordinate one ulp off, count as moved; a smaller h with
  // nothing moved keeps the grid (its reach covers it), a larger h does not.
  ParticleSet swapped = ps;
  for (int d = 0; d < 3; ++d) std::swap(swapped.x[d][3], swapped.x[d][4]);
  EXPECT_TRUE(grid->needs_rebuild(swapped, 4));
  ParticleSet ulp = ps;
  ulp.x[2][999] = std::nextafter(ulp.x[2][999], 1e300);
  EXPECT_TRUE(grid->needs_rebuild(ulp, 4));
  ParticleSet shrunk = ps, grown = ps;
  for (double& h : shrunk.h) h *= 0.9;
  for (double& h : grown.h) h *= 1.001;
  EXPECT_FALSE(grid->needs_rebuild(shrunk, 4));
  expect_same(direct_pairs(shrunk), search(*grid, shrunk));
  EXPECT_TRUE(grid->needs_rebuild(grown, 4));
}

TEST(LinkedList, LocalityOrderIsAPermutationAndKeepsSearchExact) {
  ParticleSet ps = make_set(Layout::clustered, 3, 2000, true, 8u);
  std::mt19937_64 rng(1);
  std::vector<Index> shuffle(ps.n_real);
  std::iota(shuffle.begin(), shuffle.end(), Index(0));
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  ps.permute(shuffle);
  add_ghosts(ps, 0.3);
  auto grid = make_nnps("linked_list", "{}");
  grid->build(ps, kKappa);
  const std::vector<Index> order = grid->locality_order(ps);
  ASSERT_EQ(order.size(), ps.n_real);
  std::vector<Index> check = order;
  std::sort(check.begin(), check.end());
  for (std::size_t k = 0; k < check.size(); ++k) ASSERT_EQ(check[k], Index(k));
  // Cell order puts spatial neighbours near each other: mean index distance to a neighbour
  // drops well below the shuffled set's ~N/3.
  const auto mean_gap = [](const std::vector<std::vector<Index>>& pairs) {
    double s = 0.0, n = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      for (Index j : pairs[i]) s += std::abs(double(j) - double(i)), n += 1.0;
    return s / n;
  };
  ps.clear_ghosts();
  const double before = mean_gap(direct_pairs(ps));
  ps.permute(order);
  add_ghosts(ps, 0.3);
  EXPECT_TRUE(grid->needs_rebuild(ps, 0));  // slots now hold other particles
  grid->build(ps, kKappa);
  const auto want = direct_pairs(ps);
  expect_same(want, search(*grid, ps));
  ParticleSet reals = ps;
  reals.clear_ghosts();
  EXPECT_LT(mean_gap(direct_pairs(reals)), 0.25 * before);
}

TEST(LinkedList, FineCellsCutCandidatesPerNeighbour) {
  // Uniform 3D lattice, h = 1.2 dx: one cell per support gives about 27/(4pi/3) = 6.4
  // candidates per neighbour, two cells about 125/8/(4pi/3) = 3.7 (plus boundary effects).
  ParticleSet ps = make_set(Layout::lattice, 3, 27000, false, 1u);
  for (double& h : ps.h) h *= 1.2;
  double ratio[2];
  for (int cps = 1; cps <= 2; ++cps) {
    auto grid = make_nnps("linked_list", "{cells_per_support: " + std::to_string(cps) + "}");
    grid->build(ps, kKappa);
    const Found f = search(*grid, ps);
    ratio[cps - 1] = double(f.candidates) / double(total_pairs(f.pairs));
  }
  EXPECT_LT(ratio[0], 7.5);
  EXPECT_GT(ratio[0], 5.0);
  EXPECT_LT(ratio[1], 4.6);
  EXPECT_LT(ratio[1], 0.75 * ratio[0]);
}

TEST(LinkedList, DegenerateSets) {
  // One particle; all particles at one point; two far-apart clusters (sparse box).
  ParticleSet one = make_set(Layout::random, 3, 1, false, 2u);
  auto grid = make_nnps("linked_list", "{}");
  grid->build(one, kKappa);
  std::vector<Index> cand;
  grid->candidates(one, 0, cand);
  EXPECT_TRUE(cand.empty());

  ParticleSet same = make_set(Layout::random, 2, 50, false, 2u);
  for (std::size_t i = 0; i < same.size(); ++i) same.x[0][i] = same.x[1][i] = 0.5;
  grid->build(same, kKappa);
  expect_same(direct_pairs(same), search(*grid, same));

  ParticleSet sparse = make_set(Layout::random, 3, 400, false, 2u);
  for (std::size_t i = 0; i < 200; ++i) sparse.x[2][i] += 1e6;  // 1000 km apart
  grid->build(sparse, kKappa);
  expect_same(direct_pairs(sparse), search(*grid, sparse));
}

TEST(LinkedList, OverflowingExtentIsAnErrorNotAHang) {
  // Two particles at +-1.7e308: the box's extent is infinite. This used to spin forever
  // enlarging the cell edge; now it is a RunError naming the axis.
  ParticleSet ps = make_set(Layout::random, 2, 10, false, 5u);
  ps.x[0][0] = 1.7e308;
  ps.x[0][1] = -1.7e308;
  auto grid = make_nnps("linked_list", "{}");
  try {
    grid->build(ps, kKappa);
    FAIL() << "no error";
  } catch (const armando::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("more than a double can hold"), std::string::npos)
        << e.what();
  }
}

TEST(LinkedList, RejectsBadParameters) {
  EXPECT_THROW(make_nnps("linked_list", "{refresh: 0}"), armando::InputError);
  EXPECT_THROW(make_nnps("linked_list", "{skin: -0.1}"), armando::InputError);
  EXPECT_THROW(make_nnps("linked_list", "{cells_per_support: 5}"), armando::InputError);
  EXPECT_THROW(make_nnps("linked_list", "{refesh: 2}"), armando::InputError);
}

}  // namespace

// The stored lists (stored_list: true) give the grid's blocks bit for bit: same entries in
// the same order, every array equal, at the build and at later evaluations while the skin
// covers the motion, and after h changed (the lists are dropped for the grid's rows).
TEST(LinkedList, StoredListKeepsTheGridsBlocksBitForBit) {
  for (int dim = 1; dim <= 3; ++dim) {
    SCOPED_TRACE("dim " + std::to_string(dim));
    ParticleSet ps = make_set(Layout::random, dim, dim == 1 ? 300 : 1500, true, 41u);
    const TestKernel k(dim);
    const armando::KernelTable kt(k);
    auto rows = make_nnps("linked_list", "{refresh: 10, skin: 0.3}");
    auto stored = make_nnps("linked_list", "{refresh: 10, skin: 0.3, stored_list: true}");
    rows->build(ps, kKappa);
    stored->build(ps, kKappa);
    double hmax = 0.0;
    for (double h : ps.h) hmax = std::max(hmax, h);
    const auto same_blocks = [&](const ParticleSet& now) {
      rows->prepare(now);
      stored->prepare(now);
      armando::NeighbourScratch sa, sb;
      armando::NeighbourBlock a, b;
      std::size_t differ = 0, pairs = 0;
      const auto want = direct_pairs(now);
      for (std::size_t i = 0; i < now.size(); ++i) {
        rows->neighbours(now, kt, i, sa, a);
        stored->neighbours(now, kt, i, sb, b);
        const auto n = static_cast<long>(a.n);
        bool eq = a.n == b.n && std::equal(a.j.begin(), a.j.begin() + n, b.j.begin());
        for (auto m : {&armando::NeighbourBlock::dx, &armando::NeighbourBlock::dy,
                       &armando::NeighbourBlock::dz, &armando::NeighbourBlock::r,
                       &armando::NeighbourBlock::w, &armando::NeighbourBlock::gx,
                       &armando::NeighbourBlock::gy, &armando::NeighbourBlock::gz})
          eq = eq && std::equal((a.*m).begin(), (a.*m).begin() + n, (b.*m).begin());
        std::vector<Index> got(b.j.begin(), b.j.begin() + static_cast<long>(b.n));
        std::sort(got.begin(), got.end());
        differ += static_cast<std::size_t>(!eq || got != want[i]);
        pairs += b.n;
      }
      EXPECT_EQ(differ, 0u) << "particles whose stored-list block differs";
      EXPECT_GT(pairs, 4 * now.size());
    };
    same_blocks(ps);  // first evaluation of the build: the grid's rows
    jiggle(ps, 0.2 * 0.3 * hmax, 3u);
    ASSERT_FALSE(stored->needs_rebuild(ps, 1));
    same_blocks(ps);  // second: the lists are built (from the build's positions) and used
    jiggle(ps, 0.2 * 0.3 * hmax, 4u);
    ASSERT_FALSE(stored->needs_rebuild(ps, 2));
    same_blocks(ps);
    for (double& h : ps.h) h *= 1.02;  // kappa/2 dh = 0.07 skin: the grid still covers it
    ASSERT_FALSE(stored->needs_rebuild(ps, 3));
    same_blocks(ps);
    // Beyond half the skin since the build: a rebuild is due, as for the grid alone.
    jiggle(ps, 0.3 * 0.3 * hmax, 5u);
    jiggle(ps, 0.3 * 0.3 * hmax, 6u);
    if (stored->needs_rebuild(ps, 4)) {
      rows->build(ps, kKappa);
      stored->build(ps, kKappa);
    }
    same_blocks(ps);
  }
}

// The setup's memory check of a distributed run, node by node (parallel/node_memory.hpp): a
// rank's share, the sum of a node's ranks against that node's memory, the messages.
#include "armando/parallel/node_memory.hpp"

#include <gtest/gtest.h>

#include <string>

using armando::SetupEstimate;
using namespace armando::parallel;

namespace {

constexpr double GiB = 1024.0 * 1024.0 * 1024.0;

SetupEstimate estimate(double particles) {
  SetupEstimate e;
  e.particles = particles;
  e.bytes = armando::estimate_base_bytes + armando::estimate_bytes_per_particle * particles;
  return e;
}

// The ranks [first, first + ranks) of a job of `job` ranks on one node, each with its load.
NodeLoad node(const SetupEstimate& e, int first, int ranks, int job, double available,
              bool whole_set = false, bool gathers = false) {
  NodeLoad n;
  n.name = "node" + std::to_string(first / ranks);
  n.first_rank = first;
  n.last_rank = first + ranks - 1;
  n.ranks = ranks;
  n.job_ranks = job;
  n.available = available;
  for (int r = first; r < first + ranks; ++r) {
    const RankLoad l = rank_load(e, r, job, whole_set, gathers);
    n.particles += l.particles;
    n.bytes += l.bytes;
  }
  return n;
}

}  // namespace

TEST(NodeMemory, ARankHoldsItsShareAndItsBase) {
  const SetupEstimate e = estimate(1e8);
  const RankLoad l = rank_load(e, 3, 8, false, false);
  EXPECT_DOUBLE_EQ(l.particles, 1.25e7);
  EXPECT_DOUBLE_EQ(l.bytes,
                   estimate_rank_base_bytes + armando::estimate_bytes_per_particle * 1.25e7);
  // Every rank builds the whole set for a setup that needs every particle.
  EXPECT_DOUBLE_EQ(rank_load(e, 3, 8, true, false).particles, 1e8);
  // Rank 0 alone holds the gathered copy of a gathering writer.
  EXPECT_DOUBLE_EQ(rank_load(e, 0, 8, false, true).bytes - l.bytes,
                   estimate_gathered_bytes_per_particle * 1e8);
  EXPECT_DOUBLE_EQ(rank_load(e, 1, 8, false, true).bytes, l.bytes);
  // One process: the serial estimate.
  EXPECT_DOUBLE_EQ(rank_load(e, 0, 1, false, true).bytes, e.bytes);
}

// A case larger than one node (the check of the whole case against one node refused it) runs
// on two: each node's ranks hold half of it.
TEST(NodeMemory, ACaseLargerThanOneNodeFitsOnTwo) {
  const SetupEstimate e = estimate(2e7);  // ~16.8 GiB
  ASSERT_GT(e.bytes, 12 * GiB);
  for (int first : {0, 4}) {
    const NodeLoad n = node(e, first, 4, 8, 12 * GiB);
    EXPECT_NEAR(n.particles, 1e7, 1e-6);
    EXPECT_LT(n.bytes, 12 * GiB);
    EXPECT_EQ(node_refusal(n, e.bytes), "");
  }
  // On one node of 12 GiB the 8 ranks need the whole case and more (their bases).
  const NodeLoad all = node(e, 0, 8, 8, 12 * GiB);
  EXPECT_GT(all.bytes, e.bytes);
  EXPECT_NE(node_refusal(all, e.bytes), "");
  // Every rank building the whole set: each node needs 4 whole sets.
  EXPECT_NE(node_refusal(node(e, 0, 4, 8, 40 * GiB, true), e.bytes), "");
}

TEST(NodeMemory, TheRefusalNamesTheNodeItsRanksAndTheFigures) {
  const SetupEstimate e = estimate(2e7);
  const NodeLoad n = node(e, 4, 4, 8, 4 * GiB);
  const std::string why = node_refusal(n, e.bytes);
  EXPECT_NE(why.find("node node1 (ranks 4-7 of 8): its 4 ranks need about 8.6 GiB for 1e+07 "
                     "particles (the whole case about 17 GiB) but only 4.0 GiB of memory are "
                     "available there"),
            std::string::npos)
      << why;
  EXPECT_NE(why.find("--no-memory-check"), std::string::npos) << why;
  // Unknown memory: no refusal.
  NodeLoad unknown = n;
  unknown.available = 0;
  EXPECT_EQ(node_refusal(unknown, e.bytes), "");
}

TEST(NodeMemory, ARankPastItsAddressSpaceLimitIsRefused) {
  const RankLoad l = rank_load(estimate(1e7), 2, 4, false, false);
  EXPECT_EQ(rank_refusal(2, l, 0), "");
  EXPECT_EQ(rank_refusal(2, l, 4 * GiB), "");
  const std::string why = rank_refusal(2, l, 1 * GiB);
  EXPECT_NE(why.find("rank 2 needs about 2.1 GiB for 2500000 particles but its address space "
                     "is limited to 1.0 GiB"),
            std::string::npos)
      << why;
}

// The setup's memory check of a distributed run, node by node: each rank estimates what it
// will hold (its share of the particles, the whole set where a setup needs every particle on
// every rank, and rank 0's gathered copy for writers that gather), the ranks of one machine
// (MPI_COMM_TYPE_SHARED) add theirs, and the sum is compared with that machine's memory. So
// a case larger than one node runs on enough nodes, and one that would exhaust a node is
// refused before any particle is made, naming the node and the figures.
#pragma once

#include <string>

#include "armando/setup_estimate.hpp"

namespace armando::parallel {

// Resident bytes of a rank before any particle: MPI started (42 MiB measured, rounded up).
inline constexpr double estimate_rank_base_bytes = 48.0 * 1048576.0;
// Rank 0 gathering every particle for a writer (Domain::gather): the records received and the
// particle set unpacked from them, alive together, ~200 B a particle each.
inline constexpr double estimate_gathered_bytes_per_particle = 400.0;

// What one rank will hold.
struct RankLoad {
  double particles = 0;  // the most particles it holds
  double bytes = 0;
};

// Rank `rank` of `ranks` for the estimate `e`: its share N / ranks, or all N when every rank
// builds the whole set (`whole_set`), plus the gathered copy on rank 0 when `gathers`.
RankLoad rank_load(const SetupEstimate& e, int rank, int ranks, bool whole_set, bool gathers);

// The ranks of one machine and what they need together.
struct NodeLoad {
  std::string name;  // the machine's name (MPI_Get_processor_name)
  int first_rank = 0, last_rank = 0, ranks = 1, job_ranks = 1;
  double particles = 0;  // summed over its ranks
  double bytes = 0;      // summed over its ranks
  double available = 0;  // node_memory_bytes() there (0: unknown)
};

// The refusal for a node whose ranks need more than it has (empty when they fit or the
// memory is unknown); `case_bytes`: the whole case's estimate, for the message.
std::string node_refusal(const NodeLoad& node, double case_bytes);
// The refusal for a rank whose own need exceeds its address-space limit (0: none).
std::string rank_refusal(int rank, const RankLoad& load, double limit);

// ARMANDO_RANKS_PER_NODE from the environment: the machine's ranks counted in groups of this
// many, each as one node (0: unset, the machine is the node). InputError when not a whole
// number >= 1. The same value on every rank (mpirun -x), so all fail alike.
int ranks_per_node_override();

// Collective: every rank passes its load; the ranks of each machine add theirs and compare
// the sum with the machine's memory (read once there), and each rank its own with its
// RLIMIT_AS. InputError with the first refusal (lowest rank) on every rank, unless `allow`.
// With one rank: check_memory(e, allow).
void check_node_memory(const SetupEstimate& e, const RankLoad& mine, bool allow);

}  // namespace armando::parallel

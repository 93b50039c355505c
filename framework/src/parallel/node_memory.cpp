#include "armando/parallel/node_memory.hpp"

#include <algorithm>
#include <cstdlib>

#include "armando/error.hpp"
#include "armando/parallel/comm.hpp"

#if ARMANDO_HAVE_MPI
#include <mpi.h>
#endif

namespace armando::parallel {

RankLoad rank_load(const SetupEstimate& e, int rank, int ranks, bool whole_set, bool gathers) {
  RankLoad l;
  l.particles = whole_set || ranks <= 1 ? e.particles : e.particles / ranks;
  l.bytes = (ranks > 1 ? estimate_rank_base_bytes : estimate_base_bytes) +
            estimate_bytes_per_particle * l.particles;
  if (gathers && rank == 0 && ranks > 1)
    l.bytes += estimate_gathered_bytes_per_particle * e.particles;
  return l;
}

std::string node_refusal(const NodeLoad& n, double case_bytes) {
  if (!(n.available > 0) || n.bytes <= n.available) return {};
  // Ranks placed round robin over the nodes are not consecutive: name the lowest then.
  const std::string ranks =
      n.ranks == 1 ? "rank " + std::to_string(n.first_rank)
      : n.last_rank - n.first_rank + 1 == n.ranks
          ? "ranks " + std::to_string(n.first_rank) + "-" + std::to_string(n.last_rank)
          : std::to_string(n.ranks) + " ranks from " + std::to_string(n.first_rank);
  return "node " + n.name + " (" + ranks + " of " + std::to_string(n.job_ranks) + "): its " +
         std::to_string(n.ranks) + (n.ranks == 1 ? " rank needs" : " ranks need") + " about " +
         human_bytes(n.bytes) + " for " + human_count(n.particles) +
         " particles (the whole case about " + human_bytes(case_bytes) + ") but only " +
         human_bytes(n.available) +
         " of memory are available there; use more nodes or fewer ranks a node, coarsen dx, or "
         "give --no-memory-check to try anyway";
}

std::string rank_refusal(int rank, const RankLoad& load, double limit) {
  if (!(limit > 0) || load.bytes <= limit) return {};
  return "rank " + std::to_string(rank) + " needs about " + human_bytes(load.bytes) + " for " +
         human_count(load.particles) + " particles but its address space is limited to " +
         human_bytes(limit) + " (ulimit -v); raise the limit, use more ranks, or give " +
         "--no-memory-check to try anyway";
}

int ranks_per_node_override() {
  const char* v = std::getenv("ARMANDO_RANKS_PER_NODE");
  if (v == nullptr || *v == '\0') return 0;
  char* end = nullptr;
  const long k = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || k < 1 || k > 1000000)
    throw InputError(std::string("ARMANDO_RANKS_PER_NODE=") + v +
                     ": expected a whole number of ranks, 1 or more");
  return static_cast<int>(k);
}

void check_node_memory(const SetupEstimate& e, const RankLoad& mine, bool allow) {
  if (!distributed()) {
    check_memory(e, allow);
    return;
  }
  std::string refused = rank_refusal(rank(), mine, process_memory_limit());
#if ARMANDO_HAVE_MPI
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank(), MPI_INFO_NULL, &node);
  int node_rank = 0, node_size = 1;
  MPI_Comm_rank(node, &node_rank);
  // ARMANDO_RANKS_PER_NODE=k: the machine's ranks counted in groups of k, each group as if
  // on a node of its own (a many-node job tried on one machine; the tests).
  const int per_node = ranks_per_node_override();
  int group = 0;
  if (per_node > 0) {
    group = node_rank / per_node;
    MPI_Comm machine = node;
    MPI_Comm_split(machine, group, node_rank, &node);
    MPI_Comm_free(&machine);
    MPI_Comm_rank(node, &node_rank);
  }
  MPI_Comm_size(node, &node_size);
  NodeLoad n;
  n.ranks = node_size;
  n.job_ranks = size();
  double sums[2] = {mine.particles, mine.bytes};
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, node);
  n.particles = sums[0];
  n.bytes = sums[1];
  int span[2] = {rank(), -rank()};  // the first and the last rank of the node
  MPI_Allreduce(MPI_IN_PLACE, span, 2, MPI_INT, MPI_MIN, node);
  n.first_rank = span[0];
  n.last_rank = -span[1];
  // The machine's memory as its first rank reads it (estimate_setup() has read it on every
  // rank, so a bad ARMANDO_NODE_MEMORY stopped them all before this).
  double available = node_rank == 0 ? node_memory_bytes() : 0.0;
  MPI_Bcast(&available, 1, MPI_DOUBLE, 0, node);
  n.available = available;
  if (node_rank == 0 && refused.empty()) {
    char name[MPI_MAX_PROCESSOR_NAME] = {};
    int len = 0;
    MPI_Get_processor_name(name, &len);
    n.name.assign(name, static_cast<std::size_t>(std::max(len, 0)));
    if (per_node > 0) {
      n.name.push_back('/');
      n.name.append(std::to_string(group));
    }
    refused = node_refusal(n, e.bytes);
  }
  MPI_Comm_free(&node);
#endif
  refused = first_of_ranks(refused);
  if (!refused.empty() && !allow) throw InputError(refused);
}

}  // namespace armando::parallel

// The points of a region (a lattice, a mesh's inside lattice points) numbered in one order,
// plane by plane across the lattice's slowest axis, counted in parallel: the planes are cut
// into chunks, each part (rank) counts only its own chunks, and one sum over the parts gives
// every chunk's count. A part then finds the planes that hold its rows (planes_holding) and
// enumerates those only, so no part counts or lists the whole region.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "armando/io/row_share.hpp"

namespace armando {

class PlaneChunks {
 public:
  // What a range of planes [first, last) holds: its points, and those of them an earlier
  // region also holds (or a mesh's two elements claim).
  struct Count {
    double points = 0, overlapping = 0;
  };
  using CountPlanes = std::function<Count(std::int64_t first, std::int64_t last)>;
  // Adds a vector element by element over the parts (MPI_Allreduce); empty: this process
  // counts every part's chunks itself (the parts of one process, in tests).
  using SumParts = std::function<void(std::span<double>)>;

  // Counts `planes` planes as part `share.part` of `share.parts`: 16 chunks a part (fewer
  // when there are fewer planes), the part's own chunks by count(), then sum_parts.
  PlaneChunks(std::int64_t planes, RowShare share, const CountPlanes& count,
              const SumParts& sum_parts);

  double points() const { return total_.points; }
  double overlapping() const { return total_.overlapping; }

  // The planes [first_plane, end_plane) that hold the points numbered [first, end) of the
  // region, and the number of the first point of first_plane (`before`: skip so many). An
  // empty range when end <= first.
  struct Planes {
    std::int64_t first_plane = 0, end_plane = 0;
    std::size_t before = 0;
  };
  Planes planes_holding(std::size_t first, std::size_t end) const;

 private:
  std::int64_t plane_of_chunk(std::size_t q) const {
    return planes_ * static_cast<std::int64_t>(q) / static_cast<std::int64_t>(chunks_);
  }
  std::int64_t planes_ = 0;
  std::size_t chunks_ = 1;
  std::vector<double> count_;  // points of each chunk
  Count total_;
};

}  // namespace armando

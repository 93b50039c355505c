// A uniform grid of cells over a bounding box with the particles binned by a counting sort.
//
// The particles of one cell are contiguous in `sorted()`, and cells are numbered row-major
// (x fastest), so a row of adjacent cells along x is one contiguous range: a neighbour query
// copies a few ranges instead of visiting cells one by one. The grid is a plain object built
// from a box (no global state), so a subdomain can own one. The build is serial: at 1M
// particles it takes ~12 ms of CPU, and OpenMP loops here measured slower (memory-bound
// loops, barrier cost) on the 2-core development machine.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "armando/particles.hpp"

namespace armando::nnps {

struct Box {
  double lo[3] = {0.0, 0.0, 0.0};
  double hi[3] = {0.0, 0.0, 0.0};
};

// Box around particles [0, count) of ps in the first `dim` axes (NaN coordinates ignored).
Box bounding_box(const ParticleSet& ps, std::size_t count, int dim);

class CellGrid {
 public:
  // Bin particles [0, count) of ps into cells of edge `edge` [m] covering `box` in the first
  // `dim` axes. When that would make more than `max_cells` cells (sparse or elongated sets)
  // the edge is enlarged: larger cells only add candidates, never lose a neighbour.
  void build(const ParticleSet& ps, std::size_t count, int dim, const Box& box, double edge,
             std::size_t max_cells);

  // Append every particle j != i whose cell lies within `reach` [m] of particle i's cell
  // (per-axis gaps between cells), i.e. a superset of the particles within `reach` of i's
  // position at build time. i must be one of the binned particles. Thread-safe.
  void gather(std::size_t i, double reach, std::vector<Index>& out) const;

  double edge() const { return edge_; }
  std::size_t cells() const { return start_.empty() ? 0 : start_.size() - 1; }
  std::size_t count() const { return cell_.size(); }
  // Particle indices sorted by cell (row-major), each cell's particles in index order.
  const std::vector<Index>& sorted() const { return sorted_; }

 private:
  int dim_ = 3;
  int n_[3] = {1, 1, 1};  // cells per axis
  double lo_[3] = {0.0, 0.0, 0.0};
  double edge_ = 1.0;
  double inv_edge_ = 1.0;
  std::vector<std::uint32_t> cell_;   // cell of each particle
  std::vector<std::uint32_t> slot_;   // position of each particle in sorted_
  std::vector<std::uint32_t> start_;  // cells()+1 offsets into sorted_
  std::vector<Index> sorted_;
};

}  // namespace armando::nnps

// Neighbour search interface and the per-particle neighbour block the pair loops read.
#pragma once

#include <cstddef>
#include <vector>

#include "armando/kernel.hpp"
#include "armando/particles.hpp"
#include "armando/registry.hpp"

namespace armando {

// All neighbours j of one particle i (j != i) within the kernel support kappa * h_ij,
// h_ij = (h_i + h_j)/2, with the kernel already evaluated. dx = x_i - x_j; grad = grad_i W_ij.
struct NeighbourBlock {
  std::size_t n = 0;
  std::vector<Index> j;
  std::vector<double> dx, dy, dz, r, w, gx, gy, gz;
  void clear() { n = 0; }
  void reserve(std::size_t k);
  // Make room for k entries (n is kept): fill_block() sizes a block once per candidate list
  // and then writes the arrays directly.
  void ensure(std::size_t k);
  void push(Index jj, double ddx, double ddy, double ddz, double rr, double ww, double g);
};

// Candidate generator. build() may be called every step or every `refresh` steps; between
// rebuilds candidates() must still return a superset of the true neighbours (a skin).
class NeighbourSearch {
 public:
  using Base = NeighbourSearch;
  static constexpr const char* category = "nnps";
  virtual ~NeighbourSearch() = default;

  // (Re)build over all particles in ps (ghosts included). kappa: kernel support in units of h.
  virtual void build(const ParticleSet& ps, double kappa) = 0;
  // True when the structure must be rebuilt before the next candidates() call.
  virtual bool needs_rebuild(const ParticleSet& ps, long step) const = 0;
  // Append to `out` every j != i that may lie within kappa*(h_i+h_j)/2 of i.
  virtual void candidates(const ParticleSet& ps, std::size_t i, std::vector<Index>& out) const = 0;
  // A cache-friendly order of the real particles (e.g. by cell), or empty for none.
  virtual std::vector<Index> locality_order(const ParticleSet& ps) const {
    (void)ps;
    return {};
  }
};

// Fill `block` for particle i from a candidate list: exact distance check, kernel from table.
void fill_block(const ParticleSet& ps, const KernelTable& kt, std::size_t i,
                const std::vector<Index>& cand, NeighbourBlock& block);

}  // namespace armando

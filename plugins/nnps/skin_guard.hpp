// Decides whether a neighbour structure built some steps ago still finds every pair.
//
// At build time each particle i is given a search reach R_i = kappa (h_i + h_max0)/2 + s,
// with h_max0 the largest h then and s the skin distance. A pair that is within its
// support kappa (h_i + h_j)/2 now was, at build time, closer than that support plus both
// displacements, so it is still found while
//     2 max_i |x_i - x_i0| + kappa/2 (h_max - h_max0) <= s .
// With fixed h this is the usual "no particle moved more than half the skin". The check
// follows particle slots, so it stays valid after a permutation that keeps every slot's
// position (and fails, forcing a rebuild, otherwise).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "armando/particles.hpp"

namespace armando::nnps {

class SkinGuard {
 public:
  // Record positions of all particles (ghosts included) and their largest h, h_max; skin in m.
  // Without `positions` (a structure rebuilt every step: refresh 1, no skin, so the guard is
  // asked only by a second evaluation within a step) a 64-bit fingerprint of the positions'
  // bits stands for them (24 B a particle less): holds() is then true only for positions
  // bit for bit as recorded (d = 0; a changed set passes with probability 2^-64) and h_max
  // not grown past the skin, and false for any motion, where the positions would also have
  // allowed motion covered by a shrinking h.
  void record(const ParticleSet& ps, double kappa, double skin, double h_max,
              bool positions = true);
  // True while the structure recorded last is still complete for ps (same particle count).
  bool holds(const ParticleSet& ps) const;

  double h_max() const { return h_max_; }
  double skin() const { return skin_; }
  double kappa() const { return kappa_; }
  std::size_t count() const { return count_; }
  // Coordinate d of every particle as recorded (index order).
  const double* recorded(int d) const { return x0_[static_cast<std::size_t>(d)].data(); }

 private:
  std::array<std::vector<double>, 3> x0_;
  std::size_t count_ = 0;
  std::uint64_t fingerprint_ = 0;  // without positions
  double h_max_ = 0.0;
  double skin_ = 0.0;
  double kappa_ = 2.0;
};

// Largest smoothing length of particles [0, count) of ps (0 for none).
double max_h(const ParticleSet& ps, std::size_t count);

}  // namespace armando::nnps

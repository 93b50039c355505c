#include "pair_list.hpp"

namespace armando::nnps {

// Scalar: runs twice per list build, over ~3 candidates per neighbour (the query filters
// ~1.2).
std::size_t PairList::collect(const CellGrid& grid, const RangeQuery& at, double half_kappa,
                              double skin, std::size_t i, const std::vector<std::uint32_t>& ranges,
                              std::uint32_t* out) {
  const double* X = at.x;
  const double* Y = at.y;
  const double* Z = at.z;
  const double* H = at.h;
  const std::uint32_t self = grid.slot(i);
  const double xi = X[self], yi = Y[self], zi = Z[self], hi = H[self];
  std::size_t count = 0;
  for (std::size_t r = 0; r + 1 < ranges.size(); r += 2)
    for (std::uint32_t k = ranges[r]; k < ranges[r + 1]; ++k) {
      const double ddx = xi - X[k], ddy = yi - Y[k], ddz = zi - Z[k];
      const double s = half_kappa * (hi + H[k]) + skin;
      if (k == self || !(ddx * ddx + ddy * ddy + ddz * ddz < s * s)) continue;
      if (out) out[count] = k;
      ++count;
    }
  return count;
}

}  // namespace armando::nnps

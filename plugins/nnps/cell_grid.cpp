#include "cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace armando::nnps {
namespace {

// Cell of coordinate x along one axis, clamped into the grid (NaN goes to cell 0).
inline int axis_cell(double x, double lo, double inv_edge, int n) {
  const double s = (x - lo) * inv_edge;
  if (!(s > 0.0)) return 0;
  if (s >= static_cast<double>(n - 1)) return n - 1;
  return static_cast<int>(s);
}

// Cells along one axis for an extent; at least one.
inline double axis_cells(double extent, double edge) {
  return std::floor(std::max(extent, 0.0) / edge) + 1.0;
}

}  // namespace

Box bounding_box(const ParticleSet& ps, std::size_t count, int dim) {
  Box b;
  for (int d = 0; d < dim; ++d) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    const double* x = ps.x[static_cast<std::size_t>(d)].data();
    for (std::size_t i = 0; i < count; ++i) {
      if (x[i] < lo) lo = x[i];
      if (x[i] > hi) hi = x[i];
    }
    if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
    b.lo[d] = lo;
    b.hi[d] = hi;
  }
  return b;
}

void CellGrid::build(const ParticleSet& ps, std::size_t count, int dim, const Box& box, double edge,
                     std::size_t max_cells) {
  if (dim < 1 || dim > 3) throw std::invalid_argument("CellGrid: dim must be 1, 2 or 3");
  if (count >= std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("CellGrid: too many particles for 32-bit indices");
  dim_ = dim;
  double extent_max = 0.0;
  for (int d = 0; d < dim; ++d) extent_max = std::max(extent_max, box.hi[d] - box.lo[d]);
  if (!(edge > 0.0) || !std::isfinite(edge)) edge = extent_max > 0.0 ? extent_max : 1.0;

  // Enlarge the edge until the cell count fits (a sparse set must not cost a dense grid).
  max_cells = std::clamp<std::size_t>(max_cells, 1, std::numeric_limits<std::uint32_t>::max() / 2);
  for (;;) {
    double total = 1.0;
    for (int d = 0; d < dim; ++d) total *= axis_cells(box.hi[d] - box.lo[d], edge);
    if (total <= static_cast<double>(max_cells)) break;
    edge *= std::max(1.01, std::pow(total / static_cast<double>(max_cells), 1.0 / dim));
  }
  edge_ = edge;
  inv_edge_ = 1.0 / edge;
  for (int d = 0; d < 3; ++d) {
    lo_[d] = d < dim ? box.lo[d] : 0.0;
    n_[d] = d < dim ? static_cast<int>(axis_cells(box.hi[d] - box.lo[d], edge)) : 1;
  }
  const std::size_t ncells = static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) *
                             static_cast<std::size_t>(n_[2]);

  cell_.resize(count);
  slot_.resize(count);
  sorted_.resize(count);
  const double* x = ps.x[0].data();
  const double* y = ps.x[1].data();
  const double* z = ps.x[2].data();
  for (std::size_t i = 0; i < count; ++i) {
    const int cx = axis_cell(x[i], lo_[0], inv_edge_, n_[0]);
    const int cy = dim_ > 1 ? axis_cell(y[i], lo_[1], inv_edge_, n_[1]) : 0;
    const int cz = dim_ > 2 ? axis_cell(z[i], lo_[2], inv_edge_, n_[2]) : 0;
    cell_[i] = static_cast<std::uint32_t>(cx + n_[0] * (cy + n_[1] * cz));
  }

  // Counting sort. start_[c] first holds the count of cell c-1, then the prefix sums; the
  // scatter advances start_[c] to the end of cell c, and a shift restores the begin offsets.
  start_.assign(ncells + 1, 0);
  for (std::size_t i = 0; i < count; ++i) ++start_[cell_[i] + 1];
  for (std::size_t c = 1; c <= ncells; ++c) start_[c] += start_[c - 1];
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t s = start_[cell_[i]]++;
    sorted_[s] = static_cast<Index>(i);
    slot_[i] = s;
  }
  for (std::size_t c = ncells; c > 0; --c) start_[c] = start_[c - 1];
  start_[0] = 0;
}

void CellGrid::gather(std::size_t i, double reach, std::vector<Index>& out) const {
  const std::uint32_t c = cell_[i];
  const int cx = static_cast<int>(c % static_cast<std::uint32_t>(n_[0]));
  const int cy =
      static_cast<int>((c / static_cast<std::uint32_t>(n_[0])) % static_cast<std::uint32_t>(n_[1]));
  const int cz = static_cast<int>(c / static_cast<std::uint32_t>(n_[0] * n_[1]));
  // Particles k cells apart along an axis are at least (k-1) edges apart there. The edge is
  // shrunk by a relative 1e-8 to absorb rounding in the cell assignment.
  const double gap_edge = edge_ * (1.0 - 1e-8);
  const double reach2 = reach * reach;
  const double kd = std::min(reach / gap_edge, 1e9);
  const int k = static_cast<int>(kd) + 1;
  const auto gap = [gap_edge](int d) {
    const int a = std::abs(d) - 1;
    return a > 0 ? a * gap_edge : 0.0;
  };
  const int z0 = std::max(cz - k, 0), z1 = std::min(cz + k, n_[2] - 1);
  const int y0 = std::max(cy - k, 0), y1 = std::min(cy + k, n_[1] - 1);
  const Index* s = sorted_.data();
  for (int zz = z0; zz <= z1; ++zz) {
    const double gz = gap(zz - cz);
    for (int yy = y0; yy <= y1; ++yy) {
      const double gy = gap(yy - cy);
      const double rest = reach2 - gy * gy - gz * gz;
      if (rest <= 0.0) continue;
      const int kx = static_cast<int>(std::min(std::sqrt(rest) / gap_edge, 1e9)) + 1;
      const int x0 = std::max(cx - kx, 0), x1 = std::min(cx + kx, n_[0] - 1);
      const std::size_t row = static_cast<std::size_t>(n_[0]) *
                              (static_cast<std::size_t>(yy) +
                               static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(zz));
      const std::uint32_t b = start_[row + static_cast<std::size_t>(x0)];
      const std::uint32_t e = start_[row + static_cast<std::size_t>(x1) + 1];
      if (yy == cy && zz == cz) {  // i's own row: leave i out
        const std::uint32_t si = slot_[i];
        out.insert(out.end(), s + b, s + si);
        out.insert(out.end(), s + si + 1, s + e);
      } else {
        out.insert(out.end(), s + b, s + e);
      }
    }
  }
}

}  // namespace armando::nnps

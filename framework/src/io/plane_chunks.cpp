#include "armando/io/plane_chunks.hpp"

#include <algorithm>

namespace armando {

PlaneChunks::PlaneChunks(std::int64_t planes, RowShare share, const CountPlanes& count,
                         const SumParts& sum_parts)
    : planes_(std::max<std::int64_t>(planes, 0)) {
  const auto parts = static_cast<std::size_t>(std::max(share.parts, 1));
  chunks_ = std::max<std::size_t>(
      1, std::min<std::size_t>(16 * parts, static_cast<std::size_t>(planes_)));
  // Counts and overlaps of every chunk; a part fills its own chunks [C p / P, C (p + 1) / P).
  std::vector<double> c(2 * chunks_, 0.0);
  const auto part = static_cast<std::size_t>(share.part);
  const std::size_t lo = sum_parts ? chunks_ * part / parts : 0;
  const std::size_t hi = sum_parts ? chunks_ * (part + 1) / parts : chunks_;
  for (std::size_t q = lo; q < hi; ++q) {
    const Count k = count(plane_of_chunk(q), plane_of_chunk(q + 1));
    c[q] = k.points;
    c[chunks_ + q] = k.overlapping;
  }
  if (sum_parts) sum_parts(c);
  count_.assign(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(chunks_));
  for (std::size_t q = 0; q < chunks_; ++q) {
    total_.points += c[q];
    total_.overlapping += c[chunks_ + q];
  }
}

PlaneChunks::Planes PlaneChunks::planes_holding(std::size_t first, std::size_t end) const {
  Planes p;
  if (end <= first) return p;
  // From the chunk holding point `first` to the one holding point end - 1.
  double below = 0;
  bool started = false;
  for (std::size_t q = 0; q < chunks_; ++q) {
    const double upto = below + count_[q];
    if (!started && upto > static_cast<double>(first)) {
      started = true;
      p.first_plane = plane_of_chunk(q);
      p.before = static_cast<std::size_t>(below);
    }
    if (started && upto >= static_cast<double>(end)) {
      p.end_plane = plane_of_chunk(q + 1);
      return p;
    }
    below = upto;
  }
  if (started) p.end_plane = planes_;
  return p;
}

}  // namespace armando

// A stored (Verlet) candidate list per particle, for the evaluations between grid rebuilds.
//
// build(): for every particle, the slots k of the grid's cell-ordered copies with
// r_ik < kappa (h_i + h_k)/2 + skin at build time, in the order the cell query visits them
// (rows of cells, slot order), i itself left out. While the skin guard holds and no h has
// changed, these are a superset of the neighbours, and filtering them with the exact test
// keeps the same slots in the same order as the cell query would: blocks are bit for bit
// those of the grid path.
//
// filter(): the exact test over i's stored slots; writes the kept slots like
// range_filter.hpp's filter_chunks() (room for 8 past the count), so fill_from_slots() and
// finish_block() follow unchanged. AVX-512 gathers eight candidates per pass where compiled
// in; the scalar loop keeps the same slots.
#pragma once

#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "armando/parallel_errors.hpp"
#include "cell_grid.hpp"
#include "range_filter.hpp"

namespace armando::nnps {

class PairList {
 public:
  // Lists of particles [0, grid.count()) on the grid's cells, from coordinates and h in
  // the grid's slot order (at.x, .y, .z, .h; the rest of `at` is unused); reach(i) is the
  // query reach of particle i (kappa (h_i + h_max)/2 + skin). OpenMP-parallel.
  template <class Reach>
  void build(const CellGrid& grid, const RangeQuery& at, double half_kappa, double skin,
             Reach&& reach);
  void clear() {  // keeps the storage for the next build
    offset_.clear();
    slots_.clear();
  }
  bool empty() const { return offset_.empty(); }
  std::size_t size(std::size_t i) const { return offset_[i + 1] - offset_[i]; }
  const std::uint32_t* slots(std::size_t i) const { return slots_.data() + offset_[i]; }
  std::size_t bytes() const { return 8 * offset_.size() + 4 * slots_.size(); }

 private:
  // Particle i's slots within reach at build time, written to `out` unless it is null;
  // returns their count.
  static std::size_t collect(const CellGrid& grid, const RangeQuery& at, double half_kappa,
                             double skin, std::size_t i, const std::vector<std::uint32_t>& ranges,
                             std::uint32_t* out);
  std::vector<std::size_t> offset_;  // count + 1 offsets into slots_
  std::vector<std::uint32_t> slots_;
};

// The exact test over `n` stored slots `list` (see the header comment); returns the count.
inline std::size_t filter_list_scalar(const RangeQuery& q, const std::uint32_t* list, std::size_t n,
                                      std::uint32_t* slots, bool& uniform_h) {
  const double* __restrict X = q.x;
  const double* __restrict Y = q.y;
  const double* __restrict Z = q.z;
  const double* __restrict H = q.h;
  std::size_t kept = 0;
  bool uni = true;
  for (std::size_t e = 0; e < n; ++e) {
    const std::uint32_t k = list[e];
    const double ddx = q.xi - X[k], ddy = q.yi - Y[k], ddz = q.zi - Z[k];
    const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
    const double s = q.half_kappa * (q.hi + H[k]);
    slots[kept] = k;
    kept += static_cast<std::size_t>(r2 < s * s);
    uni &= H[k] == q.hi;
  }
  uniform_h = uniform_h && uni;
  return kept;
}

#ifdef ARMANDO_RANGE_FILTER_AVX512
inline std::size_t filter_list(const RangeQuery& q, const std::uint32_t* list, std::size_t n,
                               std::uint32_t* slots, bool& uniform_h) {
  const __m512d xi = _mm512_set1_pd(q.xi), yi = _mm512_set1_pd(q.yi), zi = _mm512_set1_pd(q.zi);
  const __m512d hi = _mm512_set1_pd(q.hi), hk = _mm512_set1_pd(q.half_kappa);
  std::size_t kept = 0;
  __mmask8 h_differs = 0;
  for (std::size_t e = 0; e < n; e += 8) {
    const std::size_t left = n - e;
    const auto live = static_cast<__mmask8>(left >= 8 ? 0xffu : (1u << left) - 1u);
    const __m256i k8 = _mm256_maskz_loadu_epi32(live, list + e);
    const __m512d zero = _mm512_setzero_pd();
    const __m512d dx = _mm512_sub_pd(xi, _mm512_mask_i32gather_pd(zero, live, k8, q.x, 8));
    const __m512d dy = _mm512_sub_pd(yi, _mm512_mask_i32gather_pd(zero, live, k8, q.y, 8));
    const __m512d dz = _mm512_sub_pd(zi, _mm512_mask_i32gather_pd(zero, live, k8, q.z, 8));
    const __m512d h = _mm512_mask_i32gather_pd(zero, live, k8, q.h, 8);
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                     _mm512_mul_pd(dz, dz));
    const __m512d s = _mm512_mul_pd(hk, _mm512_add_pd(hi, h));
    const __mmask8 keep = _mm512_mask_cmp_pd_mask(live, r2, _mm512_mul_pd(s, s), _CMP_LT_OQ);
    h_differs =
        static_cast<__mmask8>(h_differs | _mm512_mask_cmp_pd_mask(live, h, hi, _CMP_NEQ_UQ));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(slots + kept),
                        _mm256_maskz_compress_epi32(keep, k8));
    kept += static_cast<std::size_t>(__builtin_popcount(keep));
  }
  uniform_h = uniform_h && h_differs == 0;
  return kept;
}
#else
inline std::size_t filter_list(const RangeQuery& q, const std::uint32_t* list, std::size_t n,
                               std::uint32_t* slots, bool& uniform_h) {
  return filter_list_scalar(q, list, n, slots, uniform_h);
}
#endif

// Two passes, count then fill, so that the lists are written in place into storage kept
// from build to build (no per-thread parts to concatenate, no fresh pages each build).
template <class Reach>
void PairList::build(const CellGrid& grid, const RangeQuery& at, double half_kappa, double skin,
                     Reach&& reach) {
  const std::size_t n = grid.count();
  offset_.assign(n + 1, 0);
  ParallelErrors errors;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (std::size_t i = 0; i < n; ++i) offset_[i + 1] += offset_[i];
      slots_.resize(offset_[n]);
    }
#pragma omp parallel
    {
      std::vector<std::uint32_t> ranges;
#pragma omp for schedule(dynamic, 256)
      for (std::size_t i = 0; i < n; ++i)
        errors.capture(i, [&] {
          ranges.clear();
          grid.for_each_range(i, reach(i), [&](std::uint32_t lo, std::uint32_t hi_end) {
            if (lo != hi_end) ranges.insert(ranges.end(), {lo, hi_end});
          });
          if (pass == 0)
            offset_[i + 1] = collect(grid, at, half_kappa, skin, i, ranges, nullptr);
          else
            collect(grid, at, half_kappa, skin, i, ranges, slots_.data() + offset_[i]);
        });
    }
    errors.rethrow();
  }
}

}  // namespace armando::nnps

// The distance test over one contiguous range of cell-ordered candidates.
//
// For slots k in [lo, hi_end) of the sorted coordinate copies, a candidate is kept when
// r^2 < (kappa (h_i + h_k)/2)^2 and k != self; its particle index (index[k]), dx = x_i - x_k
// and r^2 are written
// at out.n, out.n + 1, ... (the caller leaves 8 spare entries after the range's length:
// the vector form stores whole registers). Returns the new count and clears `uniform_h`
// when some candidate has h_k != h_i.
//
// With AVX-512 (F and VL) eight candidates go through one register pass and the kept ones
// are packed with register compresses; otherwise a scalar loop keeps a candidate by
// advancing the write index (branch-free: about one candidate in three is a neighbour, a
// pattern no branch predictor learns). Both give the same entries in the same order.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#define ARMANDO_RANGE_FILTER_AVX512 1
#endif

#include "armando/particles.hpp"

namespace armando::nnps {

struct RangeOut {
  Index* j;
  double *dx, *dy, *dz, *r2;
  std::size_t n;
};

struct RangeQuery {
  const double *x, *y, *z, *h;  // sorted copies
  const Index* index;            // particle index of each slot
  double xi, yi, zi, hi;
  double half_kappa;
  std::uint32_t self;  // i's own slot
};

inline std::size_t filter_range_scalar(const RangeQuery& q, std::uint32_t lo, std::uint32_t hi_end,
                                       RangeOut o, bool& uniform_h) {
  const double* __restrict X = q.x;
  const double* __restrict Y = q.y;
  const double* __restrict Z = q.z;
  const double* __restrict H = q.h;
  const Index* __restrict I = q.index;
  Index* __restrict J = o.j;
  double* __restrict DX = o.dx;
  double* __restrict DY = o.dy;
  double* __restrict DZ = o.dz;
  double* __restrict R = o.r2;
  const double xi = q.xi, yi = q.yi, zi = q.zi, hi = q.hi, half_kappa = q.half_kappa;
  const std::uint32_t self = q.self;
  std::size_t n = o.n;
  bool uni = true;
  for (std::uint32_t k = lo; k < hi_end; ++k) {
    const double ddx = xi - X[k], ddy = yi - Y[k], ddz = zi - Z[k];
    const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
    const double s = half_kappa * (hi + H[k]);
    J[n] = I[k];
    DX[n] = ddx;
    DY[n] = ddy;
    DZ[n] = ddz;
    R[n] = r2;
    n += static_cast<std::size_t>((r2 < s * s) & (k != self));
    uni &= H[k] == hi;
  }
  uniform_h = uniform_h && uni;
  return n;
}

#ifdef ARMANDO_RANGE_FILTER_AVX512
inline std::size_t filter_range(const RangeQuery& q, std::uint32_t lo, std::uint32_t hi_end,
                                RangeOut o, bool& uniform_h) {
  const __m512d xi = _mm512_set1_pd(q.xi), yi = _mm512_set1_pd(q.yi), zi = _mm512_set1_pd(q.zi);
  const __m512d hi = _mm512_set1_pd(q.hi), hk = _mm512_set1_pd(q.half_kappa);
  const __m256i self = _mm256_set1_epi32(static_cast<int>(q.self));
  const __m256i step = _mm256_set1_epi32(8);
  __m256i slots = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(lo)),
                                   _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7));
  static_assert(sizeof(Index) == 4, "the compress below packs 32-bit indices");
  std::size_t n = o.n;
  __mmask8 h_differs = 0;
  for (std::uint32_t k = lo; k < hi_end; k += 8) {
    const std::uint32_t left = hi_end - k;
    const auto live = static_cast<__mmask8>(left >= 8 ? 0xFFu : (1u << left) - 1u);
    // (r^2 and s are computed in the same order as the scalar form: identical results.)
    const __m512d dx = _mm512_sub_pd(xi, _mm512_maskz_loadu_pd(live, q.x + k));
    const __m512d dy = _mm512_sub_pd(yi, _mm512_maskz_loadu_pd(live, q.y + k));
    const __m512d dz = _mm512_sub_pd(zi, _mm512_maskz_loadu_pd(live, q.z + k));
    const __m512d h = _mm512_maskz_loadu_pd(live, q.h + k);
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                     _mm512_mul_pd(dz, dz));
    const __m512d s = _mm512_mul_pd(hk, _mm512_add_pd(hi, h));
    __mmask8 keep = _mm512_mask_cmp_pd_mask(live, r2, _mm512_mul_pd(s, s), _CMP_LT_OQ);
    keep = static_cast<__mmask8>(keep & ~_mm256_cmpeq_epi32_mask(slots, self));
    h_differs = static_cast<__mmask8>(h_differs | _mm512_mask_cmp_pd_mask(live, h, hi, _CMP_NEQ_UQ));
    const __m256i index = _mm256_maskz_loadu_epi32(live, q.index + k);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(o.j + n),
                        _mm256_maskz_compress_epi32(keep, index));
    _mm512_storeu_pd(o.dx + n, _mm512_maskz_compress_pd(keep, dx));
    _mm512_storeu_pd(o.dy + n, _mm512_maskz_compress_pd(keep, dy));
    _mm512_storeu_pd(o.dz + n, _mm512_maskz_compress_pd(keep, dz));
    _mm512_storeu_pd(o.r2 + n, _mm512_maskz_compress_pd(keep, r2));
    n += static_cast<std::size_t>(__builtin_popcount(keep));
    slots = _mm256_add_epi32(slots, step);
  }
  uniform_h = uniform_h && h_differs == 0;
  return n;
}
#else
inline std::size_t filter_range(const RangeQuery& q, std::uint32_t lo, std::uint32_t hi_end,
                                RangeOut o, bool& uniform_h) {
  return filter_range_scalar(q, lo, hi_end, o, uniform_h);
}
#endif

}  // namespace armando::nnps

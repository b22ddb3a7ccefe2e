// What the hand-written AVX-512 kernels share: the IEEE square root, max, the
// xyz triples of 16 evaluations taken apart and put back together by
// two-source permutes, and the driver over full blocks and a masked tail.
#pragma once
#include <cstddef>
#if defined(__AVX512F__)
#include <immintrin.h>

namespace brdf::baseline_simd {
// The IEEE square root and max(a, b) (b where either is NaN, as maxps); the
// masked forms because GCC 12's -Wuninitialized trips over the unmasked
// ones' undefined pass-through operand.
inline __m512 sqrt(__m512 x) { return _mm512_mask_sqrt_ps(x, 0xffff, x); }
inline __m512 max(__m512 a, __m512 b) { return _mm512_mask_max_ps(a, 0xffff, a, b); }
// Lane i of x, y, z is component 0, 1, 2 of triple i of the 48 floats a b c.
inline void deinterleave(__m512 a, __m512 b, __m512 c, __m512 &x, __m512 &y, __m512 &z) {
  const __m512i xab = _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 0, 0, 0, 0, 0);
  const __m512i xc = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 17, 20, 23, 26, 29);
  const __m512i yab = _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 0, 0, 0, 0, 0);
  const __m512i yc = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 21, 24, 27, 30);
  const __m512i zab = _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 0, 0, 0, 0, 0, 0);
  const __m512i zc = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 19, 22, 25, 28, 31);
  x = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, xab, b), xc, c);
  y = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, yab, b), yc, c);
  z = _mm512_permutex2var_ps(_mm512_permutex2var_ps(a, zab, b), zc, c);
}
// The inverse: 48 floats of triples (x_i, y_i, z_i) in a b c.
inline void interleave(__m512 x, __m512 y, __m512 z, __m512 &a, __m512 &b, __m512 &c) {
  const __m512i a0 = _mm512_setr_epi32(0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5);
  const __m512i a1 = _mm512_setr_epi32(0, 1, 16, 3, 4, 17, 6, 7, 18, 9, 10, 19, 12, 13, 20, 15);
  const __m512i b0 = _mm512_setr_epi32(21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26);
  const __m512i b1 = _mm512_setr_epi32(0, 21, 2, 3, 22, 5, 6, 23, 8, 9, 24, 11, 12, 25, 14, 15);
  const __m512i c0 = _mm512_setr_epi32(0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0);
  const __m512i c1 = _mm512_setr_epi32(26, 1, 2, 27, 4, 5, 28, 7, 8, 29, 10, 11, 30, 13, 14, 31);
  a = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, a0, y), a1, z);
  b = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, b0, y), b1, z);
  c = _mm512_permutex2var_ps(_mm512_permutex2var_ps(x, c0, y), c1, z);
}
// Runs block(wi, wo, rgb, k0, k1, k2) on every 16 evaluations (48 floats
// of triples per array), the last ones under masks of the floats present.
template <class Block>
inline void for_blocks(std::size_t n, const float *wi, const float *wo, float *rgb, Block block) {
  std::size_t k = 0;
  for (; k + 16 <= n; k += 16)
    block(wi + 3 * k, wo + 3 * k, rgb + 3 * k, 0xffff, 0xffff, 0xffff);
  if (k < n) {
    std::size_t floats = 3 * (n - k);
    auto mask = [&](std::size_t from) {
      return __mmask16(floats <= from ? 0 : floats >= from + 16 ? 0xffff : (1u << (floats - from)) - 1);
    };
    block(wi + 3 * k, wo + 3 * k, rgb + 3 * k, mask(0), mask(16), mask(32));
  }
}
// The triples under the masks, as vectors of x, y, z.
inline void load_triples(const float *v, __mmask16 k0, __mmask16 k1, __mmask16 k2, __m512 &x, __m512 &y, __m512 &z) {
  deinterleave(_mm512_maskz_loadu_ps(k0, v), _mm512_maskz_loadu_ps(k1, v + 16), _mm512_maskz_loadu_ps(k2, v + 32), x, y,
               z);
}
inline void store_triples(float *v, __mmask16 k0, __mmask16 k1, __mmask16 k2, __m512 x, __m512 y, __m512 z) {
  __m512 a, b, c;
  interleave(x, y, z, a, b, c);
  _mm512_mask_storeu_ps(v, k0, a);
  _mm512_mask_storeu_ps(v + 16, k1, b);
  _mm512_mask_storeu_ps(v + 32, k2, c);
}
} // namespace brdf::baseline_simd
#endif

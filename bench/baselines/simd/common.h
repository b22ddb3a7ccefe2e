// What the hand-written AVX-512 kernels share: the IEEE square root, max, the
// half vector, exp2 and log2 in float (masked forms throughout: GCC 12's
// -Wuninitialized trips over the unmasked ones' undefined pass-through), the xyz triples of 16 evaluations
// taken apart and put back together by two-source permutes, and the driver
// over full blocks and a masked tail.
#pragma once
#include <cstddef>
#include <initializer_list>
#if defined(__AVX512F__)
#include <immintrin.h>

namespace brdf::baseline_simd {
// The IEEE square root, max(a, b) and min(a, b) (b where either is NaN, as
// maxps and minps); the masked forms because GCC 12's -Wuninitialized trips
// over the unmasked ones' undefined pass-through operand.
inline __m512 sqrt(__m512 x) { return _mm512_mask_sqrt_ps(x, 0xffff, x); }
inline __m512 max(__m512 a, __m512 b) { return _mm512_mask_max_ps(a, 0xffff, a, b); }
inline __m512 min(__m512 a, __m512 b) { return _mm512_mask_min_ps(a, 0xffff, a, b); }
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
// normalize(wi + wo), and N = (0, 0, 1) where it vanishes (the scalar
// baselines' halfVector).
inline void half_vector(__m512 ix, __m512 iy, __m512 iz, __m512 ox, __m512 oy, __m512 oz, __m512 &hx, __m512 &hy,
                        __m512 &hz) {
  const __m512 one = _mm512_set1_ps(1.0f);
  hx = _mm512_add_ps(ix, ox), hy = _mm512_add_ps(iy, oy), hz = _mm512_add_ps(iz, oz);
  __m512 l2 = _mm512_fmadd_ps(hx, hx, _mm512_fmadd_ps(hy, hy, _mm512_mul_ps(hz, hz)));
  __mmask16 live = _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e-30f), _CMP_GT_OQ);
  __m512 inv = _mm512_div_ps(one, sqrt(l2));
  hx = _mm512_maskz_mul_ps(live, hx, inv);
  hy = _mm512_maskz_mul_ps(live, hy, inv);
  hz = _mm512_mask_mul_ps(one, live, hz, inv);
}
// 2^x as an engineer writes it in float: x = n + f, abs(f) <= 1/2, 2^f by
// its Taylor series to degree 7 (Horner), 2^n by vscalefps, which also
// gives 0 and inf beyond float's range.
inline __m512 exp2(__m512 x) {
  __m512 n = _mm512_maskz_roundscale_ps(0xffff, x, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  __m512 f = _mm512_sub_ps(x, n);
  __m512 q = _mm512_set1_ps(1.5252733e-5f);
  for (float c : {1.5403530e-4f, 1.3333558e-3f, 9.6181291e-3f, 5.5504109e-2f, 2.4022651e-1f, 6.9314718e-1f, 1.0f})
    q = _mm512_fmadd_ps(q, f, _mm512_set1_ps(c));
  return _mm512_maskz_scalef_ps(0xffff, q, n);
}
// log2 of a positive x, in float: vgetmantps and vgetexpps split x = m 2^e
// with m in [0.75, 1.5), ln m = 2 atanh(s), s = (m - 1)/(m + 1), by its
// series to s^9.
inline __m512 log2(__m512 x) {
  const __m512 one = _mm512_set1_ps(1.0f);
  __m512 m = _mm512_maskz_getmant_ps(0xffff, x, _MM_MANT_NORM_1_2, _MM_MANT_SIGN_zero);
  __m512 e = _mm512_maskz_getexp_ps(0xffff, x);
  __mmask16 high = _mm512_cmp_ps_mask(m, _mm512_set1_ps(1.5f), _CMP_GE_OQ);
  m = _mm512_mask_mul_ps(m, high, m, _mm512_set1_ps(0.5f));
  e = _mm512_mask_add_ps(e, high, e, one);
  __m512 s = _mm512_div_ps(_mm512_sub_ps(m, one), _mm512_add_ps(m, one)), s2 = _mm512_mul_ps(s, s);
  __m512 q = _mm512_set1_ps(1.0f / 9);
  for (float c : {1.0f / 7, 1.0f / 5, 1.0f / 3, 1.0f})
    q = _mm512_fmadd_ps(q, s2, _mm512_set1_ps(c));
  return _mm512_fmadd_ps(_mm512_mul_ps(s, q), _mm512_set1_ps(2.0f * 1.44269504f), e);
}
// Runs block(wi, wo, rgb, k0, k1, k2) on every 16 evaluations (48 floats
// of triples per array), the last ones under masks of the floats present.
template <class Block>
inline void for_blocks_in_mode(std::size_t n, const float *wi, const float *wo, float *rgb, Block block) {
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
// Denormals are flushed meanwhile (MXCSR's FTZ and DAZ, the caller's mode
// restored after), as the generated eval_batch does and as an engineer who
// writes the fastest kernel sets: exp2's and pow's underflows otherwise cost
// a microcode assist per vector on Intel cores.
template <class Block>
inline void for_blocks(std::size_t n, const float *wi, const float *wo, float *rgb, Block block) {
  const unsigned mode = _mm_getcsr();
  _mm_setcsr(mode | 0x8040);
  __asm__ __volatile__("" ::: "memory");
  for_blocks_in_mode(n, wi, wo, rgb, block);
  __asm__ __volatile__("" ::: "memory");
  _mm_setcsr(mode | (_mm_getcsr() & 0x3f));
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

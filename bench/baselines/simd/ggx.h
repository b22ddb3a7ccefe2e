// examples/ggx.brdf by hand with AVX-512 intrinsics: bench/baselines/ggx.h's
// formula, 16 evaluations per step, as an engineer writes a SIMD kernel
// (the xyz triples taken apart by two-source permutes, IEEE sqrt and
// division, the tail by masked loads and stores). Params and eval<Real>
// are the scalar baseline's; without AVX-512 eval_batch is its scalar loop.
#pragma once
#include "../ggx.h"
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace brdf::baseline_simd::ggx {
using brdf::baseline::ggx::eval;
using brdf::baseline::ggx::Params;

#if defined(__AVX512F__)
namespace detail {
// The IEEE square root; the masked form because GCC 12's -Wuninitialized
// trips over the unmasked one's undefined pass-through operand.
inline __m512 sqrt(__m512 x) { return _mm512_mask_sqrt_ps(x, 0xffff, x); }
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
// 16 evaluations; in and out are 48 floats of triples each.
inline void block(const float *wi, const float *wo, const Params &p, float *rgb, __mmask16 k0, __mmask16 k1,
                  __mmask16 k2) {
  __m512 ix, iy, iz, ox, oy, oz;
  deinterleave(_mm512_maskz_loadu_ps(k0, wi), _mm512_maskz_loadu_ps(k1, wi + 16), _mm512_maskz_loadu_ps(k2, wi + 32),
               ix, iy, iz);
  deinterleave(_mm512_maskz_loadu_ps(k0, wo), _mm512_maskz_loadu_ps(k1, wo + 16), _mm512_maskz_loadu_ps(k2, wo + 32),
               ox, oy, oz);
  const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps(), pi = _mm512_set1_ps(3.14159265f);
  // normalize(wi + wo), N where it vanishes.
  __m512 hx = _mm512_add_ps(ix, ox), hy = _mm512_add_ps(iy, oy), hz = _mm512_add_ps(iz, oz);
  __m512 l2 = _mm512_fmadd_ps(hx, hx, _mm512_fmadd_ps(hy, hy, _mm512_mul_ps(hz, hz)));
  __mmask16 live = _mm512_cmp_ps_mask(l2, _mm512_set1_ps(1e-30f), _CMP_GT_OQ);
  __m512 inv = _mm512_div_ps(one, sqrt(l2));
  hx = _mm512_maskz_mul_ps(live, hx, inv);
  hy = _mm512_maskz_mul_ps(live, hy, inv);
  hz = _mm512_mask_mul_ps(one, live, hz, inv);
  const __m512 a2 = _mm512_set1_ps(p.alpha * p.alpha);
  __m512 t = _mm512_fmadd_ps(_mm512_mul_ps(hz, hz), _mm512_sub_ps(a2, one), one);
  __m512 D = _mm512_div_ps(a2, _mm512_mul_ps(_mm512_mul_ps(pi, t), t));
  auto G1 = [&](__m512 x) {
    __m512 r = sqrt(_mm512_fmadd_ps(_mm512_mul_ps(_mm512_sub_ps(one, a2), x), x, a2));
    return _mm512_div_ps(_mm512_add_ps(x, x), _mm512_add_ps(x, r));
  };
  __m512 oh = _mm512_fmadd_ps(ox, hx, _mm512_fmadd_ps(oy, hy, _mm512_mul_ps(oz, hz)));
  __m512 m = _mm512_sub_ps(one, oh), m2 = _mm512_mul_ps(m, m);
  const __m512 f0 = _mm512_set1_ps(p.f0);
  __m512 F = _mm512_fmadd_ps(_mm512_sub_ps(one, f0), _mm512_mul_ps(_mm512_mul_ps(m2, m2), m), f0);
  __m512 denominator = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(4.0f), iz), oz);
  __mmask16 lit = _mm512_cmp_ps_mask(denominator, zero, _CMP_NEQ_UQ);
  __m512 spec = _mm512_maskz_div_ps(lit, _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(D, G1(iz)), G1(oz)), F), denominator);
  __m512 r = _mm512_add_ps(_mm512_set1_ps(p.kd[0] / 3.14159265f), spec);
  __m512 g = _mm512_add_ps(_mm512_set1_ps(p.kd[1] / 3.14159265f), spec);
  __m512 b = _mm512_add_ps(_mm512_set1_ps(p.kd[2] / 3.14159265f), spec);
  __m512 out0, out1, out2;
  interleave(r, g, b, out0, out1, out2);
  _mm512_mask_storeu_ps(rgb, k0, out0);
  _mm512_mask_storeu_ps(rgb + 16, k1, out1);
  _mm512_mask_storeu_ps(rgb + 32, k2, out2);
}
} // namespace detail

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
  std::size_t k = 0;
  for (; k + 16 <= n; k += 16)
    detail::block(wi + 3 * k, wo + 3 * k, p, rgb + 3 * k, 0xffff, 0xffff, 0xffff);
  if (k < n) { // the last 3 (n - k) floats, by masks of the three vectors
    std::size_t floats = 3 * (n - k);
    auto mask = [&](std::size_t from) {
      return __mmask16(floats <= from ? 0 : floats >= from + 16 ? 0xffff : (1u << (floats - from)) - 1);
    };
    detail::block(wi + 3 * k, wo + 3 * k, p, rgb + 3 * k, mask(0), mask(16), mask(32));
  }
}
#else
inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
  brdf::baseline::ggx::eval_batch(n, wi, wo, p, rgb);
}
#endif
} // namespace brdf::baseline_simd::ggx

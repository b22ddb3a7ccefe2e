// examples/ggx.brdf by hand with AVX-512 intrinsics: bench/baselines/ggx.h's
// formula, 16 evaluations per step, as an engineer writes a SIMD kernel
// (common.h: the triples by permutes, the masked tail; IEEE sqrt and
// division). Params and eval<Real> are the scalar baseline's; without
// AVX-512 eval_batch is its scalar loop.
#pragma once
#include "../ggx.h"
#include "common.h"

namespace brdf::baseline_simd::ggx {
using brdf::baseline::ggx::eval;
using brdf::baseline::ggx::Params;

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
#if defined(__AVX512F__)
  for_blocks(n, wi, wo, rgb, [&](const float *a, const float *b, float *out, __mmask16 k0, __mmask16 k1, __mmask16 k2) {
    __m512 ix, iy, iz, ox, oy, oz;
    load_triples(a, k0, k1, k2, ix, iy, iz);
    load_triples(b, k0, k1, k2, ox, oy, oz);
    const __m512 one = _mm512_set1_ps(1.0f), pi = _mm512_set1_ps(3.14159265f);
    __m512 hx, hy, hz;
    half_vector(ix, iy, iz, ox, oy, oz, hx, hy, hz);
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
    __mmask16 lit = _mm512_cmp_ps_mask(denominator, _mm512_setzero_ps(), _CMP_NEQ_UQ);
    __m512 spec =
        _mm512_maskz_div_ps(lit, _mm512_mul_ps(_mm512_mul_ps(_mm512_mul_ps(D, G1(iz)), G1(oz)), F), denominator);
    store_triples(out, k0, k1, k2, _mm512_add_ps(_mm512_set1_ps(p.kd[0] / 3.14159265f), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.kd[1] / 3.14159265f), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.kd[2] / 3.14159265f), spec));
  });
#else
  brdf::baseline::ggx::eval_batch(n, wi, wo, p, rgb);
#endif
}
} // namespace brdf::baseline_simd::ggx

// examples/cook-torrance.brdf by hand with AVX-512 intrinsics:
// bench/baselines/cook-torrance.h's formula (Beckmann D, Cook-Torrance G,
// Schlick's F), 16 evaluations per step (common.h: the triples, the half
// vector, exp2 in float, the masked tail). The branch becomes a mask, the
// constant factors are folded once per call, G's two quotients share one
// division by O.H, and D's and the denominator's divisions become one, as
// an engineer writes it. Params and eval<Real> are the scalar baseline's;
// without AVX-512 eval_batch is its scalar loop.
#pragma once
#include "../cook-torrance.h"
#include "common.h"

namespace brdf::baseline_simd::cook_torrance {
using brdf::baseline::cook_torrance::eval;
using brdf::baseline::cook_torrance::Params;

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
#if defined(__AVX512F__)
  const float pi = 3.14159265f, m2 = p.m * p.m;
  // spec = ks D G F / (4 ci co), D = exp((nh2 - 1) / (nh2 m2)) / (pi m2 nh2^2).
  const __m512 scale = _mm512_set1_ps(p.ks / (4.0f * pi * m2)), log2eOverM2 = _mm512_set1_ps(1.44269504f / m2);
  const __m512 f0 = _mm512_set1_ps(p.f0), oneMinusF0 = _mm512_set1_ps(1.0f - p.f0);
  const float diffuse = (1.0f - p.ks) / pi;
  const __m512 one = _mm512_set1_ps(1.0f), two = _mm512_set1_ps(2.0f);
  for_blocks(n, wi, wo, rgb, [&](const float *a, const float *b, float *out, __mmask16 k0, __mmask16 k1, __mmask16 k2) {
    __m512 ix, iy, iz, ox, oy, oz, hx, hy, hz;
    load_triples(a, k0, k1, k2, ix, iy, iz);
    load_triples(b, k0, k1, k2, ox, oy, oz);
    half_vector(ix, iy, iz, ox, oy, oz, hx, hy, hz);
    const __m512 zero = _mm512_setzero_ps();
    __m512 nh2 = _mm512_mul_ps(hz, hz), cc = _mm512_mul_ps(iz, oz);
    __m512 oh = _mm512_fmadd_ps(ox, hx, _mm512_fmadd_ps(oy, hy, _mm512_mul_ps(oz, hz)));
    __mmask16 lit = _mm512_cmp_ps_mask(nh2, zero, _CMP_GT_OQ) & _mm512_cmp_ps_mask(oh, zero, _CMP_NEQ_UQ) &
                    _mm512_cmp_ps_mask(cc, zero, _CMP_NEQ_UQ);
    __m512 e = exp2(_mm512_mul_ps(log2eOverM2, _mm512_div_ps(_mm512_sub_ps(nh2, one), nh2)));
    __m512 t = _mm512_div_ps(_mm512_mul_ps(two, hz), oh);
    __m512 g = min(min(_mm512_mul_ps(t, oz), _mm512_mul_ps(t, iz)), one);
    __m512 m = _mm512_sub_ps(one, oh), mm = _mm512_mul_ps(m, m);
    __m512 f = _mm512_fmadd_ps(oneMinusF0, _mm512_mul_ps(_mm512_mul_ps(mm, mm), m), f0);
    __m512 spec = _mm512_maskz_div_ps(lit, _mm512_mul_ps(_mm512_mul_ps(scale, e), _mm512_mul_ps(g, f)),
                                      _mm512_mul_ps(_mm512_mul_ps(nh2, nh2), cc));
    store_triples(out, k0, k1, k2, _mm512_add_ps(_mm512_set1_ps(p.kd[0] * diffuse), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.kd[1] * diffuse), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.kd[2] * diffuse), spec));
  });
#else
  brdf::baseline::cook_torrance::eval_batch(n, wi, wo, p, rgb);
#endif
}
} // namespace brdf::baseline_simd::cook_torrance

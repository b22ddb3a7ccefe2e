// examples/oren-nayar.brdf by hand with AVX-512 intrinsics: the qualitative
// Oren-Nayar model of bench/baselines/oren-nayar.h, 16 evaluations per step
// (common.h: the triples by permutes, the masked tail; IEEE sqrt and
// division; the branches become masks). Params and eval<Real> are the
// scalar baseline's; without AVX-512 eval_batch is its scalar loop.
#pragma once
#include "../oren-nayar.h"
#include "common.h"

namespace brdf::baseline_simd::oren_nayar {
using brdf::baseline::oren_nayar::eval;
using brdf::baseline::oren_nayar::Params;

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
#if defined(__AVX512F__)
  const float s2 = p.sigma * p.sigma;
  const __m512 A = _mm512_set1_ps(1.0f - 0.5f * s2 / (s2 + 0.33f)), B = _mm512_set1_ps(0.45f * s2 / (s2 + 0.09f));
  for_blocks(n, wi, wo, rgb, [&](const float *a, const float *b, float *out, __mmask16 k0, __mmask16 k1, __mmask16 k2) {
    __m512 ix, iy, iz, ox, oy, oz;
    load_triples(a, k0, k1, k2, ix, iy, iz);
    load_triples(b, k0, k1, k2, ox, oy, oz);
    const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps(), small = _mm512_set1_ps(1e-4f);
    __m512 sinI = sqrt(max(zero, _mm512_fnmadd_ps(iz, iz, one)));
    __m512 sinO = sqrt(max(zero, _mm512_fnmadd_ps(oz, oz, one)));
    __mmask16 both = _mm512_cmp_ps_mask(sinI, small, _CMP_GT_OQ) & _mm512_cmp_ps_mask(sinO, small, _CMP_GT_OQ);
    __m512 maxCos = max(
        zero, _mm512_maskz_div_ps(both, _mm512_fmadd_ps(ix, ox, _mm512_mul_ps(iy, oy)), _mm512_mul_ps(sinI, sinO)));
    __m512 absI = _mm512_abs_ps(iz), absO = _mm512_abs_ps(oz);
    __mmask16 inSteeper = _mm512_cmp_ps_mask(absI, absO, _CMP_GT_OQ); // |cos i| > |cos o|
    __m512 sinAlpha = _mm512_mask_blend_ps(inSteeper, sinI, sinO);
    __m512 tanBeta = _mm512_mask_blend_ps(inSteeper, _mm512_div_ps(sinO, absO), _mm512_div_ps(sinI, absI));
    __m512 f = _mm512_div_ps(_mm512_fmadd_ps(_mm512_mul_ps(_mm512_mul_ps(B, maxCos), sinAlpha), tanBeta, A),
                             _mm512_set1_ps(3.14159265f));
    store_triples(out, k0, k1, k2, _mm512_mul_ps(_mm512_set1_ps(p.rho[0]), f), _mm512_mul_ps(_mm512_set1_ps(p.rho[1]), f),
                  _mm512_mul_ps(_mm512_set1_ps(p.rho[2]), f));
  });
#else
  brdf::baseline::oren_nayar::eval_batch(n, wi, wo, p, rgb);
#endif
}
} // namespace brdf::baseline_simd::oren_nayar

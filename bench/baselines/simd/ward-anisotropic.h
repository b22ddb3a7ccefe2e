// examples/ward-anisotropic.brdf by hand with AVX-512 intrinsics:
// bench/baselines/ward-anisotropic.h's formula, 16 evaluations per step
// (common.h: the triples, the half vector, exp2 in float, the masked tail;
// the branch becomes a mask; the constant factors are folded once per call,
// as an engineer does). Params and eval<Real> are the scalar baseline's;
// without AVX-512 eval_batch is its scalar loop.
#pragma once
#include "../ward-anisotropic.h"
#include "common.h"

namespace brdf::baseline_simd::ward_anisotropic {
using brdf::baseline::ward_anisotropic::eval;
using brdf::baseline::ward_anisotropic::Params;

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
#if defined(__AVX512F__)
  const float pi = 3.14159265f;
  const __m512 inverseAx = _mm512_set1_ps(1.0f / p.ax), inverseAy = _mm512_set1_ps(1.0f / p.ay);
  const __m512 scale = _mm512_set1_ps(p.rho_s / (4.0f * pi * p.ax * p.ay)), minusLog2e = _mm512_set1_ps(-1.44269504f);
  for_blocks(n, wi, wo, rgb, [&](const float *a, const float *b, float *out, __mmask16 k0, __mmask16 k1, __mmask16 k2) {
    __m512 ix, iy, iz, ox, oy, oz, hx, hy, hz;
    load_triples(a, k0, k1, k2, ix, iy, iz);
    load_triples(b, k0, k1, k2, ox, oy, oz);
    half_vector(ix, iy, iz, ox, oy, oz, hx, hy, hz);
    const __m512 zero = _mm512_setzero_ps();
    __m512 cc = _mm512_mul_ps(iz, oz);
    __mmask16 lit = _mm512_cmp_ps_mask(cc, zero, _CMP_GT_OQ) & _mm512_cmp_ps_mask(hz, zero, _CMP_NEQ_UQ);
    __m512 tx = _mm512_mul_ps(hx, inverseAx), ty = _mm512_mul_ps(hy, inverseAy);
    __m512 e = _mm512_div_ps(_mm512_fmadd_ps(tx, tx, _mm512_mul_ps(ty, ty)), _mm512_mul_ps(hz, hz));
    __m512 spec = _mm512_maskz_div_ps(lit, _mm512_mul_ps(scale, exp2(_mm512_mul_ps(e, minusLog2e))), sqrt(cc));
    store_triples(out, k0, k1, k2, _mm512_add_ps(_mm512_set1_ps(p.rho_d[0] / pi), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.rho_d[1] / pi), spec),
                  _mm512_add_ps(_mm512_set1_ps(p.rho_d[2] / pi), spec));
  });
#else
  brdf::baseline::ward_anisotropic::eval_batch(n, wi, wo, p, rgb);
#endif
}
} // namespace brdf::baseline_simd::ward_anisotropic

// examples/paper/blinn-phong-params.brdf by hand with AVX-512 intrinsics:
// bench/baselines/blinn-phong-params.h's formula, 16 evaluations per step
// (common.h: the triples, the half vector, log2 and exp2 in float, the
// masked tail). pow(x, c) = 2^(c log2 x) in float, 0 at x = 0 (c >= 1):
// the pow an engineer writes, whose float interior loses up to
// c log2(x) ulps where the header's double interior loses none.
// Params and eval<Real> are the scalar baseline's; without AVX-512
// eval_batch is its scalar loop.
#pragma once
#include "../blinn-phong-params.h"
#include "common.h"

namespace brdf::baseline_simd::blinn_phong_params {
using brdf::baseline::blinn_phong_params::eval;
using brdf::baseline::blinn_phong_params::Params;

inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) {
#if defined(__AVX512F__)
  const __m512 c = _mm512_set1_ps(p.c), ks = _mm512_set1_ps(p.ks);
  for_blocks(n, wi, wo, rgb, [&](const float *a, const float *b, float *out, __mmask16 k0, __mmask16 k1, __mmask16 k2) {
    __m512 ix, iy, iz, ox, oy, oz, hx, hy, hz;
    load_triples(a, k0, k1, k2, ix, iy, iz);
    load_triples(b, k0, k1, k2, ox, oy, oz);
    half_vector(ix, iy, iz, ox, oy, oz, hx, hy, hz);
    const __m512 zero = _mm512_setzero_ps();
    __m512 d = max(zero, iz);
    __mmask16 up = _mm512_cmp_ps_mask(hz, zero, _CMP_GT_OQ);
    __m512 s = _mm512_maskz_mul_ps(up, ks, exp2(_mm512_mul_ps(c, log2(hz))));
    store_triples(out, k0, k1, k2, _mm512_fmadd_ps(_mm512_set1_ps(p.kd[0]), d, s),
                  _mm512_fmadd_ps(_mm512_set1_ps(p.kd[1]), d, s), _mm512_fmadd_ps(_mm512_set1_ps(p.kd[2]), d, s));
  });
#else
  brdf::baseline::blinn_phong_params::eval_batch(n, wi, wo, p, rgb);
#endif
}
} // namespace brdf::baseline_simd::blinn_phong_params

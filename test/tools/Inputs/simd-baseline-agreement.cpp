// The hand-written SIMD kernels of bench/baselines/simd/ against their
// scalar baselines: 61 random direction pairs (three full 16-lane blocks
// and a masked tail of 13), within 1e-5 relative: a kernel fuses into FMAs
// where clang++ leaves the scalar code unfused (measured up to 4e-6, GGX's
// G1 and D amplify the rounding; Blinn-Phong's float pow, 2.6e-6 at
// c = 32); and nothing is written past the end.
#include "simd/blinn-phong-params.h"
#include "simd/cook-torrance.h"
#include "simd/ggx.h"
#include "simd/oren-nayar.h"
#include "simd/ward-anisotropic.h"
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

template <class Params, class Scalar, class Simd>
bool agree(const char *name, Scalar scalarBatch, Simd simdBatch) {
  const std::size_t n = 61;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> wi, wo;
  for (std::size_t i = 0; i < 2 * n; ++i) {
    float v[3] = {u(rng), u(rng), std::fabs(u(rng))}, l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for (float x : v)
      (i < n ? wi : wo).push_back(x / l);
  }
  Params p;
  std::vector<float> scalar(3 * n), simd(3 * n + 3, -7.0f);
  scalarBatch(n, wi.data(), wo.data(), p, scalar.data());
  simdBatch(n, wi.data(), wo.data(), p, simd.data());
  unsigned bad = 0;
  for (std::size_t k = 0; k < 3 * n; ++k)
    bad += !(std::fabs(simd[k] - scalar[k]) <= 1e-5f * std::fabs(scalar[k]));
  bad += simd[3 * n] != -7.0f; // nothing written past the end
  std::printf("%s %s: %u of %zu values differ\n", bad ? "FAIL" : "ok", name, bad, 3 * n);
  return bad == 0;
}

int main() {
  bool ok = agree<brdf::baseline::ggx::Params>("ggx", brdf::baseline::ggx::eval_batch,
                                                brdf::baseline_simd::ggx::eval_batch);
  ok &= agree<brdf::baseline::oren_nayar::Params>("oren-nayar", brdf::baseline::oren_nayar::eval_batch,
                                                   brdf::baseline_simd::oren_nayar::eval_batch);
  ok &= agree<brdf::baseline::ward_anisotropic::Params>("ward-anisotropic",
                                                        brdf::baseline::ward_anisotropic::eval_batch,
                                                        brdf::baseline_simd::ward_anisotropic::eval_batch);
  ok &= agree<brdf::baseline::blinn_phong_params::Params>("blinn-phong-params",
                                                          brdf::baseline::blinn_phong_params::eval_batch,
                                                          brdf::baseline_simd::blinn_phong_params::eval_batch);
  ok &= agree<brdf::baseline::cook_torrance::Params>("cook-torrance", brdf::baseline::cook_torrance::eval_batch,
                                                     brdf::baseline_simd::cook_torrance::eval_batch);
  return ok ? 0 : 1;
}

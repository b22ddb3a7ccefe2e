// What the hand-written baselines share: the interface of a generated C++
// header (Params, eval<Real>, eval_batch), so brdf-bench measures both in
// the same loop. Each baseline is written as a careful engineer writes a
// BxDF in plain C++ (pbrt-v4's style): the local frame, cosines read off
// the z components, products reused, no library beyond <cmath>.
#pragma once
#include <cmath>
#include <cstddef>

namespace brdf::baseline {
template <class Real> inline constexpr Real kPi = Real(3.141592653589793);
template <class Real> inline Real schlickWeight(Real c) {
  Real m = Real(1) - c, m2 = m * m;
  return m2 * m2 * m;
}
template <class Real> struct Half {
  Real x, y, z;
};
// normalize(wi + wo); N (0, 0, 1) where it vanishes, as the guard pass does.
template <class Real> inline Half<Real> halfVector(const Real wi[3], const Real wo[3]) {
  Real x = wi[0] + wo[0], y = wi[1] + wo[1], z = wi[2] + wo[2];
  Real l2 = x * x + y * y + z * z;
  if (!(l2 > Real(1e-30)))
    return {Real(0), Real(0), Real(1)};
  Real inv = Real(1) / std::sqrt(l2);
  return {x * inv, y * inv, z * inv};
}
} // namespace brdf::baseline

#define BRDF_BASELINE_BATCH                                                                          \
  inline void eval_batch(std::size_t n, const float *wi, const float *wo, const Params &p, float *rgb) { \
    for (std::size_t k = 0; k < n; ++k)                                                              \
      eval<float>(wi + 3 * k, wo + 3 * k, p, rgb + 3 * k);                                           \
  }

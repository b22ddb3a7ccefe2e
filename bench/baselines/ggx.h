// examples/ggx.brdf: Lambert plus GGX D, separable Smith G1 and Schlick's F.
#pragma once
#include "common.h"
namespace brdf::baseline::ggx {
struct Params {
  float alpha = 0.3f;
  float f0 = 0.04f;
  float kd[3] = {0.5f, 0.5f, 0.5f};
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Real ci = wi[2], co = wo[2];
  Half<Real> h = halfVector(wi, wo);
  Real a2 = Real(p.alpha) * Real(p.alpha);
  Real t = h.z * h.z * (a2 - Real(1)) + Real(1);
  Real D = a2 / (kPi<Real> * t * t);
  auto G1 = [&](Real x) { return Real(2) * x / (x + std::sqrt(a2 + (Real(1) - a2) * x * x)); };
  Real oh = wo[0] * h.x + wo[1] * h.y + wo[2] * h.z;
  Real F = Real(p.f0) + (Real(1) - Real(p.f0)) * schlickWeight(oh);
  Real denominator = Real(4) * ci * co;
  Real spec = denominator != Real(0) ? D * G1(ci) * G1(co) * F / denominator : Real(0);
  for (int k = 0; k < 3; ++k)
    rgb[k] = Real(p.kd[k]) / kPi<Real> + spec;
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::ggx

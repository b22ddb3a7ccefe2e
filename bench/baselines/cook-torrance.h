// examples/cook-torrance.brdf: Beckmann D, Cook-Torrance G, Schlick's F.
#pragma once
#include "common.h"
namespace brdf::baseline::cook_torrance {
struct Params {
  float kd[3] = {0.6f, 0.4f, 0.3f};
  float ks = 0.5f;
  float m = 0.3f;
  float f0 = 0.04f;
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Real ci = wi[2], co = wo[2];
  Half<Real> h = halfVector(wi, wo);
  Real nh = h.z, nh2 = nh * nh, m2 = Real(p.m) * Real(p.m);
  Real spec = 0;
  Real oh = wo[0] * h.x + wo[1] * h.y + wo[2] * h.z;
  if (nh2 > Real(0) && oh != Real(0) && ci * co != Real(0)) {
    Real D = std::exp((nh2 - Real(1)) / (nh2 * m2)) / (kPi<Real> * m2 * nh2 * nh2);
    Real G = std::fmin(Real(1), std::fmin(Real(2) * nh * co / oh, Real(2) * nh * ci / oh));
    Real F = Real(p.f0) + (Real(1) - Real(p.f0)) * schlickWeight(oh);
    spec = Real(p.ks) * D * G * F / (Real(4) * ci * co);
  }
  for (int k = 0; k < 3; ++k)
    rgb[k] = Real(p.kd[k]) * (Real(1) - Real(p.ks)) / kPi<Real> + spec;
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::cook_torrance

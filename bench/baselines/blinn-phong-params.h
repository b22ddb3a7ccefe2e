// examples/paper/blinn-phong-params.brdf (@cosine): kd max(0, N.I) + ks (N.H)^c.
#pragma once
#include "common.h"
namespace brdf::baseline::blinn_phong_params {
struct Params {
  float kd[3] = {0.8f, 0.3f, 0.2f};
  float ks = 0.5f;
  float c = 32.0f;
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Half<Real> h = halfVector(wi, wo);
  Real d = wi[2] > Real(0) ? wi[2] : Real(0);
  Real s = Real(p.ks) * std::pow(h.z > Real(0) ? h.z : Real(0), Real(p.c));
  for (int k = 0; k < 3; ++k)
    rgb[k] = Real(p.kd[k]) * d + s;
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::blinn_phong_params

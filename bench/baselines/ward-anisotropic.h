// examples/ward-anisotropic.brdf: Ward's anisotropic Gaussian lobe.
#pragma once
#include "common.h"
namespace brdf::baseline::ward_anisotropic {
struct Params {
  float rho_d[3] = {0.3f, 0.3f, 0.3f};
  float rho_s = 0.1f;
  float ax = 0.15f;
  float ay = 0.45f;
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Real ci = wi[2], co = wo[2];
  Half<Real> h = halfVector(wi, wo);
  Real spec = 0;
  if (ci * co > Real(0) && h.z != Real(0)) {
    Real hx = h.x / Real(p.ax), hy = h.y / Real(p.ay);
    spec = Real(p.rho_s) * std::exp(-(hx * hx + hy * hy) / (h.z * h.z)) /
           (Real(4) * kPi<Real> * Real(p.ax) * Real(p.ay) * std::sqrt(ci * co));
  }
  for (int k = 0; k < 3; ++k)
    rgb[k] = Real(p.rho_d[k]) / kPi<Real> + spec;
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::ward_anisotropic

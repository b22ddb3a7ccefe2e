// examples/principled-lite.brdf: Burley diffuse, GGX specular with
// Schlick's F, and a GTR1 clearcoat (Burley 2012).
#pragma once
#include "common.h"
namespace brdf::baseline::principled_lite {
struct Params {
  float base_color[3] = {0.8f, 0.5f, 0.3f};
  float metallic = 0.0f;
  float roughness = 0.5f;
  float clearcoat = 0.5f;
  float clearcoat_gloss = 0.8f;
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Real nl = wi[2], nv = wo[2];
  Half<Real> h = halfVector(wi, wo);
  Real nh = h.z, lh = wi[0] * h.x + wi[1] * h.y + wi[2] * h.z;
  Real s2 = h.x * h.x + h.y * h.y; // |N x H|^2
  Real rough = Real(p.roughness), metal = Real(p.metallic);
  Real fd90 = Real(0.5) + Real(2) * lh * lh * rough;
  Real diffuse = (Real(1) + (fd90 - Real(1)) * schlickWeight(nl)) * (Real(1) + (fd90 - Real(1)) * schlickWeight(nv)) *
                 (Real(1) - metal) / kPi<Real>;
  Real a = rough * rough, a2 = a * a;
  Real t = a2 * nh * nh + s2;
  Real Ds = a2 / (kPi<Real> * t * t);
  auto G1 = [](Real x, Real k2) { return Real(2) * x / (x + std::sqrt(k2 + (Real(1) - k2) * x * x)); };
  Real denominator = Real(4) * nl * nv;
  Real w = schlickWeight(lh);
  Real g = denominator != Real(0) ? G1(nl, a2) * G1(nv, a2) / denominator : Real(0);
  Real gloss = Real(p.clearcoat_gloss);
  Real ac = Real(0.1) * (Real(1) - gloss) + Real(0.001) * gloss, ac2 = ac * ac;
  Real Dc = (ac2 - Real(1)) / (kPi<Real> * std::log(ac2) * (ac2 * nh * nh + s2));
  Real coat = denominator != Real(0)
                  ? Real(p.clearcoat) * Real(0.25) * (Real(0.04) + Real(0.96) * w) * Dc * G1(nl, Real(0.0625)) *
                        G1(nv, Real(0.0625)) / denominator
                  : Real(0);
  for (int k = 0; k < 3; ++k) {
    Real base = Real(p.base_color[k]);
    Real f0 = Real(0.04) * (Real(1) - metal) + base * metal;
    rgb[k] = base * diffuse + (f0 + (Real(1) - f0) * w) * Ds * g + coat;
  }
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::principled_lite

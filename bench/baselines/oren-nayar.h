// examples/oren-nayar.brdf: the qualitative Oren-Nayar model, as pbrt's
// OrenNayar::f writes it (sines and the azimuth cosine from components).
#pragma once
#include "common.h"
namespace brdf::baseline::oren_nayar {
struct Params {
  float rho[3] = {0.8f, 0.6f, 0.5f};
  float sigma = 0.5f;
};
template <class Real> void eval(const Real wi[3], const Real wo[3], const Params &p, Real rgb[3]) {
  Real s2 = Real(p.sigma) * Real(p.sigma);
  Real A = Real(1) - Real(0.5) * s2 / (s2 + Real(0.33)), B = Real(0.45) * s2 / (s2 + Real(0.09));
  Real ci = wi[2], co = wo[2];
  Real sinI = std::sqrt(std::fmax(Real(0), Real(1) - ci * ci)), sinO = std::sqrt(std::fmax(Real(0), Real(1) - co * co));
  Real maxCos = 0;
  if (sinI > Real(1e-4) && sinO > Real(1e-4))
    maxCos = std::fmax(Real(0), (wi[0] * wo[0] + wi[1] * wo[1]) / (sinI * sinO));
  Real sinAlpha, tanBeta;
  if (std::fabs(ci) > std::fabs(co)) {
    sinAlpha = sinO;
    tanBeta = sinI / std::fabs(ci);
  } else {
    sinAlpha = sinI;
    tanBeta = sinO / std::fabs(co);
  }
  Real f = (A + B * maxCos * sinAlpha * tanBeta) / kPi<Real>;
  for (int k = 0; k < 3; ++k)
    rgb[k] = Real(p.rho[k]) * f;
}
BRDF_BASELINE_BATCH
} // namespace brdf::baseline::oren_nayar

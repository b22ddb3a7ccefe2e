// Only this file includes lambert.h: touching lambert.brdf recompiles it alone.
#include "lambert.h"
#include <cmath>
#include <cstdio>

bool checkLambert() {
  const float wi[3] = {0, 0, 1}, wo[3] = {0.6f, 0, 0.8f};
  float rgb[3];
  brdf::lambert::eval(wi, wo, brdf::lambert::Params{}, rgb);
  const float pi = 3.14159265f;
  bool ok = std::fabs(rgb[0] - 0.8f / pi) < 1e-6f && std::fabs(rgb[2] - 0.25f / pi) < 1e-6f;
  std::printf("lambert.h: f = %.6f %.6f %.6f %s\n", rgb[0], rgb[1], rgb[2], ok ? "ok" : "WRONG");
  return ok;
}

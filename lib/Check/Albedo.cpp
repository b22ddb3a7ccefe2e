#include "brdf/Albedo.h"
#include "brdf/StressSet.h"
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace brdf {

namespace {
// Mean and standard error from a sum and a sum of squares over n samples.
void meanAndSigma(double sum, double sumSquares, size_t n, double &mean, double &sigma) {
  mean = sum / double(n);
  double variance = std::max(0.0, (sumSquares / double(n) - mean * mean) * double(n) / double(n - 1));
  sigma = std::sqrt(variance / double(n));
}
} // namespace

AlbedoEstimate directionalAlbedo(const Function &f, Interpreter<double> &interp, const std::vector<Vec3d> &params,
                                 double thetaDegrees, unsigned gridSide) {
  AlbedoEstimate est;
  est.thetaDegrees = thetaDegrees;
  Vec3d wo = directionAt(thetaDegrees, 0);
  unsigned side = std::max(1u, gridSide);
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> jitter(0, 1);
  double sum[4] = {0, 0, 0, 0}, sumSquares[4] = {0, 0, 0, 0}; // r, g, b, luminance
  for (unsigned i = 0; i < side; ++i)
    for (unsigned j = 0; j < side; ++j) {
      double u1 = (i + jitter(rng)) / side, u2 = (j + jitter(rng)) / side;
      double radius = std::sqrt(u1), phi = 2 * std::numbers::pi * u2, z = std::sqrt(std::max(0.0, 1 - u1));
      if (z <= 0)
        continue;
      Vec3d wi{radius * std::cos(phi), radius * std::sin(phi), z};
      Vec3d v = interp.evaluate(wi, wo, params);
      Vec3d sample;
      for (int k = 0; k < 3; ++k)
        sample[k] = std::numbers::pi * (f.cosineIncluded ? v[k] / z : v[k]);
      double lum = rec709Luminance(sample);
      if (!std::isfinite(sample[0]) || !std::isfinite(sample[1]) || !std::isfinite(sample[2]) ||
          !std::isfinite(lum * lum)) {
        ++est.nonFinite;
        continue;
      }
      ++est.samples;
      for (int k = 0; k < 4; ++k) {
        double x = k < 3 ? sample[k] : lum;
        sum[k] += x;
        sumSquares[k] += x * x;
      }
    }
  if (!est.defined())
    return est;
  for (int k = 0; k < 3; ++k)
    meanAndSigma(sum[k], sumSquares[k], est.samples, est.albedo[k], est.sigma[k]);
  meanAndSigma(sum[3], sumSquares[3], est.samples, est.luminance, est.luminanceSigma);
  return est;
}

} // namespace brdf

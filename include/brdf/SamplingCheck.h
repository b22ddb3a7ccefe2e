// Verifying a sampler as Mitsuba and pbrt verify theirs (docs/sampling.md):
// a chi-square goodness-of-fit test of the directions sample() draws
// against the density pdf() states, over a (cos theta, phi) grid of the
// hemisphere, with each cell's expected count integrated from pdf; the
// density's integral against the share of samples that land above the
// surface; and the variance of a Monte Carlo albedo estimate under the
// sampler against cosine sampling.
#pragma once
#include "brdf/Sampler.h"
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace brdf {

struct SamplingCheckOptions {
  unsigned cosThetaBins = 10; // cells of equal solid angle: uniform in cos theta
  unsigned phiBins = 20;
  size_t samples = 200000;
  std::uint64_t seed = 1;
  // Cells whose expected count is below this are pooled into one
  // (Mitsuba's chi2 test: 5).
  double minimumExpected = 5;
};

struct SamplingCheckResult {
  double chiSquare = 0;
  unsigned degreesOfFreedom = 0;
  double pValue = 1;           // P(X^2 >= chiSquare) under the null hypothesis
  double pdfIntegral = 0;      // the integral of pdf over the hemisphere
  double aboveFraction = 0;    // the share of samples above the surface with pdf > 0
  double aboveSigma = 0;       // its binomial standard error
  // Per-sample variance of the luminance of f cos / pdf under the sampler,
  // and pi f cos / cos under cosine sampling (same sample count).
  double varianceSampler = 0, varianceCosine = 0;
  double albedoSampler = 0, albedoCosine = 0; // the two estimates
  std::string strategy;
};

// The checks at one outgoing direction and one set of parameter values.
SamplingCheckResult checkSampling(const Function &f, const SamplingPlan &plan, const std::vector<Vec3d> &params,
                                  const Vec3d &wo, const SamplingCheckOptions &options = {});

// The parameter sets the sampler is planned and checked at: `base` (the
// defaults, or what the user set), and every ranged float parameter at a
// quarter and at three quarters of its range.
std::vector<std::vector<Vec3d>> samplingParameterSets(const Function &f, const std::vector<Vec3d> &base);

// brdf-check --sampling: the checks at every parameter set and at theta_o
// = 10, 45 and 75 degrees (phi_o = 30), the chi-square tests judged at
// significance 0.01 over all of them (Sidak), and for each recognised lobe
// the variance on its summands alone.
struct SamplingReportRow {
  size_t parameterSet = 0;
  double thetaDegrees = 0;
  SamplingCheckResult result;
  // Per recognised lobe (plan order, the cosine lobe left out): the
  // variance ratio cosine / sampler on the lobe's summands alone.
  std::vector<std::pair<LobeKind, double>> lobeVarianceRatios;
  bool chiSquarePassed = true, integralPassed = true;
};
struct SamplingReport {
  std::string strategy;
  std::vector<Remark> remarks;
  double significance = 0; // per test, after Sidak
  std::vector<SamplingReportRow> rows;
  bool passed() const;
};
SamplingReport runSamplingReport(const Function &f, const std::vector<Vec3d> &params,
                                 const SamplingCheckOptions &options = {}, unsigned totalTests = 0);
std::string formatSamplingReportText(const SamplingReport &report, const std::string &file);
std::string formatSamplingReportJson(const SamplingReport &report, const std::string &file);

// A uniform double in [0, 1) from 53 bits of the generator: the same on
// every standard library (std::uniform_real_distribution is not).
inline double unitUniform(std::mt19937_64 &rng) { return double(rng() >> 11) * 0x1p-53; }

// P(X >= x) for X chi-square distributed with k degrees of freedom: the
// regularised upper incomplete gamma function Q(k / 2, x / 2).
double chiSquareSurvival(double x, unsigned k);

// The per-test significance that keeps the family-wise level `alpha` over
// `tests` independent tests (Sidak): 1 - (1 - alpha)^(1 / tests).
double sidakSignificance(double alpha, unsigned tests);

} // namespace brdf

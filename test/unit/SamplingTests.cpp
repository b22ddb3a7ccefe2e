// The sampler derived from the formula (docs/sampling.md): which lobe each
// summand is recognised as, however it is written; the chi-square test of
// sample() against pdf() for every example and for BRDFs not in examples/
// at three parameter sets and three outgoing angles; the density's
// integral; and the variance of a Monte Carlo albedo estimate against
// cosine sampling.
#include "TestHelpers.h"
#include "brdf/LobeAnalysis.h"
#include "brdf/Pipeline.h"
#include "brdf/SamplingCheck.h"
#include "brdf/Albedo.h"
#include "brdf/Furnace.h"
#include "brdf/EnergyCompensation.h"
#include <map>
#include <random>

using namespace brdf;
using namespace brdf::test;

namespace {

std::vector<std::string> samplingCorpus() {
  std::vector<std::string> files = exampleFiles();
  for (const auto &entry : std::filesystem::directory_iterator(BRDF_SOURCE_DIR "/test/Sampling/Inputs"))
    if (entry.path().extension() == ".brdf")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  files.erase(std::remove_if(files.begin(), files.end(),
                             [](const std::string &f) { return f.find("/paper/") != std::string::npos; }),
              files.end());
  return files;
}

std::string strategyOf(const std::string &text) {
  Compiled c = compile(text);
  REQUIRE(c.function);
  return planSampling(*c.function).strategy();
}

} // namespace

TEST_CASE("sampling: a lobe is recognised however the formula writes it", "[sampling]") {
  const std::string head = "param alpha = 0.3 in [0.05, 1]\n";
  // GGX: N.H^2 or a product, through a user function, the tan form, |N x H|^2.
  CHECK(strategyOf(head + "a2 = alpha^2\na2 / (pi * (N.H^2 * (a2 - 1) + 1)^2)") == "cosine+ggx");
  CHECK(strategyOf(head + "D(c) = alpha * alpha / (pi * (dot(N, H) * dot(N, H) * (alpha * alpha - 1) + 1)^2)\n"
                          "D(N.H) * N.I") == "cosine+ggx");
  CHECK(strategyOf(head + "c = N.H\nt = (1 - c * c) / (c * c)\n"
                          "alpha^2 / (pi * c^4 * (alpha^2 + t)^2)") == "cosine+ggx");
  CHECK(strategyOf(head + "s2 = dot(cross(N, H), cross(N, H))\n"
                          "alpha^2 / (pi * (alpha^2 * N.H * N.H + s2)^2)") == "cosine+ggx");
  // The half vector spelled out, and its z component.
  CHECK(strategyOf(head + "half = normalize(I + O)\nc = dot(half, N)\n"
                          "alpha^2 / (pi * (c * c * (alpha^2 - 1) + 1)^2)") == "cosine+ggx");
  // Beckmann with and without the 1 / cos^4 (Cook-Torrance, Ward).
  CHECK(strategyOf(head + "c = N.H\nexp((c * c - 1) / (alpha^2 * c * c)) / (pi * alpha^2 * c^4)") == "cosine+beckmann");
  CHECK(strategyOf(head + "c = N.H\nexp(-(1 - c * c) / (c * c) / alpha^2) / sqrt(N.I * N.O)") == "cosine+beckmann");
  // Powers of N.H and R.O, with pow, exp-log, and the mirror vector written out.
  CHECK(strategyOf("param e = 50 in [1, 500]\n(e + 2) / (2 * pi) * max(0, N.H)^e") == "cosine+blinn-phong");
  CHECK(strategyOf("param e = 50 in [1, 500]\nexp(e * log(max(N.H, 1e-9)))") == "cosine+blinn-phong");
  CHECK(strategyOf("param e = 50 in [1, 500]\nmax(0, R.O)^e") == "cosine+phong");
  CHECK(strategyOf("param e = 50 in [1, 500]\nm = 2 * (N.I) * N - I\npow(max(dot(m, O), 0), e)") == "cosine+phong");
  // Constants folded in, a colour factor, a diffuse base: one lobe each.
  CHECK(strategyOf("param kd: color = rgb(0.5, 0.4, 0.3)\nparam e = 20 in [1, 100]\n"
                   "kd / pi + rgb(0.2, 0.3, 0.4) * 3 * N.H^e") == "cosine+blinn-phong");
}

TEST_CASE("sampling: what is not a lobe falls back to the cosine, and says why", "[sampling]") {
  Compiled c = compile("param s = 0.3 in [0, 1]\n1 / pi * (1 - s + s * N.I * N.O)\n");
  REQUIRE(c.function);
  SamplingPlan plan = planSampling(*c.function);
  CHECK(plan.strategy() == "cosine");
  REQUIRE(plan.remarks.size() == 1);
  CHECK(plan.remarks[0].message.find("no factor of its product depends on the directions through N.H or R.O") !=
        std::string::npos);
  // A distribution in N.H of no family the sampler knows (a Gaussian in the angle).
  Compiled g = compile("param w = 0.2 in [0.05, 1]\nexp(-(acos(N.H) / w)^2)\n");
  REQUIRE(g.function);
  SamplingPlan gaussian = planSampling(*g.function);
  CHECK(gaussian.strategy() == "cosine");
  REQUIRE(gaussian.remarks.size() == 1);
  CHECK(gaussian.remarks[0].message.find("matches none of GGX, Beckmann or a power") != std::string::npos);
}

TEST_CASE("sampling: the strategy is the same at every -O level", "[sampling]") {
  for (const std::string &file : samplingCorpus()) {
    INFO(file);
    std::string reference;
    for (unsigned level : {0u, 1u, 2u, 3u}) {
      Compiled c = compile(readFile(file), file);
      REQUIRE(c.function);
      Pipeline pipeline;
      pipeline.level = level;
      REQUIRE(runPipeline(*c.function, pipeline));
      std::string strategy = planSampling(*c.function).strategy();
      if (level == 0)
        reference = strategy;
      INFO("-O" << level);
      CHECK(strategy == reference);
    }
  }
}

// Every example and every BRDF of test/Sampling/Inputs, at 3 parameter
// sets and 3 outgoing angles: sample() against pdf() by chi-square at
// significance 0.01 over all tests (Sidak), the density's integral against
// the share of samples above the surface, and, for a plan with a
// recognised lobe, a lower albedo-estimate variance than cosine sampling.
TEST_CASE("sampling: chi-square, density integral and variance over the corpus", "[sampling][slow]") {
  const std::vector<std::string> files = samplingCorpus();
  const double thetas[] = {10, 45, 75};
  const unsigned tests = unsigned(files.size()) * 3 * 3;
  const double significance = sidakSignificance(0.01, tests);
  for (const std::string &file : files) {
    Compiled c = compile(readFile(file), file);
    REQUIRE(c.function);
    SamplingPlan plan = planSampling(*c.function);
    std::vector<std::vector<Vec3d>> sets = samplingParameterSets(*c.function, defaultParamValues(*c.function));
    for (size_t s = 0; s < sets.size(); ++s)
      for (double theta : thetas) {
        INFO(file << " parameter set " << s << " theta_o " << theta << " strategy " << plan.strategy());
        SamplingCheckOptions options;
        options.seed = 1 + s * 7 + unsigned(theta);
        SamplingCheckResult r = checkSampling(*c.function, plan, sets[s], unitVector(theta, 30), options);
        INFO("chi2 " << r.chiSquare << " dof " << r.degreesOfFreedom << " p " << r.pValue << " integral "
                     << r.pdfIntegral << " above " << r.aboveFraction << " +- " << r.aboveSigma);
        CHECK(r.pValue >= significance);
        CHECK(std::fabs(r.pdfIntegral - r.aboveFraction) <= 5 * r.aboveSigma + 1e-4);
        // Each recognised lobe, on its summands alone (the plan's weight
        // function is their luminance): its sampling is no worse than the
        // cosine's.
        for (size_t k = 1; k < plan.lobes.size(); ++k) {
          const Function &summand = plan.lobes[k].weight;
          SamplingPlan own = planSampling(summand);
          REQUIRE(own.lobes.size() == 2);
          CHECK(own.lobes[1].kind == plan.lobes[k].kind);
          SamplingCheckOptions fewer = options;
          fewer.samples = 50000;
          SamplingCheckResult alone = checkSampling(summand, own, sets[s], unitVector(theta, 30), fewer);
          INFO("lobe " << lobeKindName(plan.lobes[k].kind) << " alone: variance " << alone.varianceSampler
                       << " against the cosine's " << alone.varianceCosine);
          // Equal where the lobe is no more peaked than the cosine, which then
          // samples it alone (lobe_defensive_share).
          CHECK(alone.varianceSampler <= alone.varianceCosine * (1 + 1e-12));
        }
      }
  }
}

TEST_CASE("sampling: chi-square catches a density that is not the sampler's", "[sampling]") {
  // The test must be able to fail: a GGX plan whose pdf is read with
  // alpha 10% off is rejected.
  Compiled c = compile("param alpha = 0.3 in [0.05, 1]\na2 = alpha^2\na2 / (pi * (N.H^2 * (a2 - 1) + 1)^2)\n");
  REQUIRE(c.function);
  SamplingPlan plan = planSampling(*c.function);
  REQUIRE(plan.strategy() == "cosine+ggx");
  Sampler sampler(*c.function, plan);
  std::vector<Vec3d> params = defaultParamValues(*c.function);
  Vec3d wo = unitVector(45, 30);
  std::vector<MixtureComponent> mixture = sampler.mixture(wo, params);
  REQUIRE(mixture.size() == 2);
  CHECK(std::fabs(mixture[1].parameter - 0.3) < 1e-9); // alpha read back from the formula
  // A plan for alpha = 0.33 samples differently from the one at 0.3.
  std::vector<Vec3d> other = params;
  other[0] = {0.33, 0.33, 0.33};
  SamplingCheckOptions options;
  SamplingCheckResult same = checkSampling(*c.function, plan, params, wo, options);
  CHECK(same.pValue > 0.01);
  // Draw with alpha = 0.33, judge with the density of 0.3: sample() of the
  // one and pdf() of the other, through the check's own statistics.
  std::mt19937_64 rng(3);
  std::vector<MixtureComponent> wrong = sampler.mixture(wo, other);
  const unsigned nc = 10, np = 20;
  std::vector<double> counts(nc * np, 0);
  const size_t n = 200000;
  for (size_t k = 0; k < n; ++k) {
    Vec3d wi = sampler.sampleDirection(wrong, double(rng() >> 11) * 0x1p-53, double(rng() >> 11) * 0x1p-53, wo);
    if (wi[2] <= 0)
      continue;
    double phi = std::atan2(wi[1], wi[0]);
    if (phi < 0)
      phi += 2 * M_PI;
    counts[std::min(nc - 1, unsigned(wi[2] * nc)) * np + std::min(np - 1, unsigned(phi / (2 * M_PI) * np))] += 1;
  }
  double chi2 = 0;
  unsigned cells = 0;
  for (unsigned ic = 0; ic < nc; ++ic)
    for (unsigned ip = 0; ip < np; ++ip) {
      // Expected from the right density, by a fine midpoint rule.
      double mass = 0;
      const int m = 24;
      for (int a = 0; a < m; ++a)
        for (int b = 0; b < m; ++b) {
          double cz = (ic + (a + 0.5) / m) / nc, phi = 2 * M_PI * (ip + (b + 0.5) / m) / np;
          double s = std::sqrt(1 - cz * cz);
          mass += sampler.pdf(mixture, {s * std::cos(phi), s * std::sin(phi), cz}, wo);
        }
      double expected = mass * (1.0 / (nc * m)) * (2 * M_PI / (np * m)) * n;
      if (expected < 5)
        continue;
      chi2 += (counts[ic * np + ip] - expected) * (counts[ic * np + ip] - expected) / expected;
      ++cells;
    }
  CHECK(chiSquareSurvival(chi2, cells - 1) < 1e-6);
}

TEST_CASE("sampling: chi-square survival function", "[sampling]") {
  // Values of the chi-square distribution's upper tail (tables; scipy.stats.chi2.sf).
  CHECK(chiSquareSurvival(3.841458820694124, 1) == Approx(0.05).epsilon(1e-9));
  CHECK(chiSquareSurvival(18.307038053275146, 10) == Approx(0.05).epsilon(1e-9));
  CHECK(chiSquareSurvival(135.80672317102676, 100) == Approx(0.01).epsilon(1e-8));
  CHECK(chiSquareSurvival(2, 2) == Approx(std::exp(-1.0)).epsilon(1e-12));
  CHECK(sidakSignificance(0.01, 1) == Approx(0.01));
  CHECK(sidakSignificance(0.01, 100) == Approx(1 - std::pow(0.99, 0.01)));
}

TEST_CASE("sampling: sample() is reproducible and its value is the BRDF's", "[sampling]") {
  for (const std::string &file : samplingCorpus()) {
    INFO(file);
    Compiled c = compile(readFile(file), file);
    REQUIRE(c.function);
    SamplingPlan plan = planSampling(*c.function);
    Sampler sampler(*c.function, plan);
    std::vector<Vec3d> params = defaultParamValues(*c.function);
    Vec3d wo = unitVector(40, 10);
    for (double u1 : {0.05, 0.5, 0.93})
      for (double u2 : {0.1, 0.7}) {
        SampleResult s = sampler.sample(u1, u2, wo, params);
        CHECK(s.pdf == sampler.pdf(s.wi, wo, params));
        if (s.wi[2] <= 0) {
          CHECK(s.pdf == 0);
          CHECK(s.value == Vec3d{0, 0, 0});
        } else if (s.pdf > 0) {
          CHECK(s.value == evaluateAt(*c.function, s.wi, wo));
        }
        double len = std::sqrt(s.wi[0] * s.wi[0] + s.wi[1] * s.wi[1] + s.wi[2] * s.wi[2]);
        CHECK(std::fabs(len - 1) < 1e-12);
      }
  }
}

// The furnace's estimate (the BRDF's sampler) and brdf-check's albedo
// (stratified cosine sampling) are two unbiased estimates of one integral:
// they agree within 5 combined standard errors, for every BRDF of the
// corpus at its three parameter sets.
TEST_CASE("sampling: the furnace agrees with the cosine-sampled albedo", "[sampling]") {
  FurnaceOptions options;
  options.thetaDegrees = {0, 40, 80};
  options.gridSide = 96;
  for (const std::string &file : samplingCorpus()) {
    INFO(file);
    Compiled c = compile(readFile(file), file);
    REQUIRE(c.function);
    FurnaceReport furnace = runFurnace(*c.function, defaultParamValues(*c.function), options);
    REQUIRE(furnace.curves.size() == 3);
    Interpreter<double> interp(*c.function);
    for (const FurnaceCurve &curve : furnace.curves)
      for (const FurnaceRow &row : curve.rows) {
        AlbedoEstimate cosine = directionalAlbedo(*c.function, interp, curve.params, row.thetaDegrees, 96);
        INFO(curve.label << " theta_o " << row.thetaDegrees << ": furnace " << row.albedo << " +- " << row.sigma
                         << ", cosine " << cosine.luminance << " +- " << cosine.luminanceSigma);
        CHECK(std::fabs(row.albedo - cosine.luminance) <=
              5 * std::hypot(row.sigma, cosine.luminanceSigma) + 1e-12);
      }
  }
}

namespace {
// `file` with `bindings` applied, then compensated.
std::unique_ptr<Function> compensated(const std::string &file, const std::vector<std::string> &bindings,
                                      EnergyCompensationReport &report, Compiled &keep) {
  keep = compile(readFile(file), file);
  REQUIRE(keep.function);
  REQUIRE(applyBindings(bindings, *keep.function));
  std::vector<EnergyCompensationReport> reports;
  Status done = compensateEnergy(*keep.function, nullptr, &reports);
  INFO(done.error());
  REQUIRE(done);
  REQUIRE(reports.size() == 1);
  report = reports[0];
  return std::move(keep.function);
}
} // namespace

// Kulla-Conty from the formula's own lobe: with white Fresnel and no other
// summand, the compensated BRDF's furnace is 1 within 1% at every angle and
// at the three parameter sets (the roughness at its default and at 1/4 and
// 3/4 of its range), for examples and for lobes written otherwise.
TEST_CASE("energy compensation: the white furnace of a compensated lobe is 1", "[sampling][energy]") {
  struct Case {
    std::string file;
    std::vector<std::string> bindings;
  };
  const std::vector<Case> cases = {
      {BRDF_SOURCE_DIR "/examples/ggx.brdf", {"f0=1", "kd=0"}},
      {BRDF_SOURCE_DIR "/examples/ggx-height-correlated.brdf", {"f0=1"}},
      {BRDF_SOURCE_DIR "/test/Sampling/Inputs/trowbridge-reitz-tan.brdf", {}},
      {BRDF_SOURCE_DIR "/test/Sampling/Inputs/beckmann-spizzichino.brdf", {"rs=1", "rd=0"}},
  };
  FurnaceOptions options;
  options.gridSide = 96;
  options.thetaDegrees = {0, 20, 40, 60, 75, 85};
  double worst = 0;
  for (const Case &c : cases) {
    INFO(c.file);
    Compiled keep;
    EnergyCompensationReport report;
    std::unique_ptr<Function> f = compensated(c.file, c.bindings, report, keep);
    // The fit is worst at grazing mu on the smooth end (1.2% for GGX at
    // mu = 0.05, alpha = 0.01, measured 2026-12-25), where the furnace
    // below shows it does not matter; 2% guards that figure.
    CHECK(report.maxFitError < 0.02);
    FurnaceReport furnace = runFurnace(*f, defaultParamValues(*f), options);
    for (const FurnaceCurve &curve : furnace.curves)
      for (const FurnaceRow &row : curve.rows) {
        INFO(curve.label << " theta_o " << row.thetaDegrees << ": E " << row.albedo << " +- " << row.sigma);
        CHECK(std::fabs(row.albedo - 1) <= 0.01);
        worst = std::max(worst, std::fabs(row.albedo - 1));
      }
  }
  WARN("energy compensation: worst |E - 1| " << worst);
}

TEST_CASE("energy compensation: what it cannot compensate is an error", "[sampling][energy]") {
  Compiled lambert = compile("param kd = 0.5 in [0, 1]\nkd / pi\n");
  REQUIRE(lambert.function);
  Status none = compensateEnergy(*lambert.function);
  REQUIRE_FALSE(none);
  CHECK(none.error().find("no GGX, Beckmann or Blinn-Phong lobe recognised") != std::string::npos);
  // A lobe driven by two parameters (two roughnesses multiplied).
  Compiled two = compile("param a = 0.5 in [0.1, 1]\nparam b = 0.5 in [0.1, 1]\nr = a * b\n"
                         "r^2 / (pi * (N.H^2 * (r^2 - 1) + 1)^2) / (4 * N.I * N.O)\n");
  REQUIRE(two.function);
  Status twoParameters = compensateEnergy(*two.function);
  REQUIRE_FALSE(twoParameters);
  CHECK(twoParameters.error().find("depends on 2 parameters besides fresnel() (a and b)") != std::string::npos);
}

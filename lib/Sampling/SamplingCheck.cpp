#include "brdf/SamplingCheck.h"
#include "brdf/Albedo.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace brdf {

namespace {

constexpr double kPi = 3.14159265358979323846;

// ln Gamma(a) for a > 0 (std::lgamma, which may set signgam: a > 0 here).
double logGamma(double a) { return std::lgamma(a); }

// The regularised lower incomplete gamma P(a, x) by its series, for
// x < a + 1 (Numerical Recipes, section 6.2).
double lowerSeries(double a, double x) {
  double sum = 1 / a, term = sum;
  for (int n = 1; n < 10000; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::fabs(term) < std::fabs(sum) * 1e-16)
      break;
  }
  return sum * std::exp(-x + a * std::log(x) - logGamma(a));
}

// The regularised upper incomplete gamma Q(a, x) by its continued
// fraction (modified Lentz), for x >= a + 1.
double upperFraction(double a, double x) {
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 10000; ++i) {
    double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::fabs(d) < tiny)
      d = tiny;
    c = b + an / c;
    if (std::fabs(c) < tiny)
      c = tiny;
    d = 1 / d;
    double delta = d * c;
    h *= delta;
    if (std::fabs(delta - 1) < 1e-16)
      break;
  }
  return std::exp(-x + a * std::log(x) - logGamma(a)) * h;
}

// The direction at (cos theta, phi).
Vec3d directionAt(double cosTheta, double phi) {
  double s = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
  return {s * std::cos(phi), s * std::sin(phi), cosTheta};
}

// The integral of the density over a (cos theta, phi) rectangle, whose
// area element is d cos(theta) d phi: 4 x 4 Gauss-Legendre points, checked
// against the rectangle's four quarters, which are refined where the two
// disagree.
class CellIntegrator {
public:
  CellIntegrator(const Sampler &sampler, const std::vector<MixtureComponent> &mixture, const Vec3d &wo)
      : sampler_(sampler), mixture_(mixture), wo_(wo) {}

  double integrate(double c0, double c1, double p0, double p1) {
    // Split four ways twice before judging: a peak narrower than a cell
    // must fall between enough points to be seen.
    double sum = 0;
    const int pre = 4;
    for (int i = 0; i < pre; ++i)
      for (int j = 0; j < pre; ++j) {
        double a0 = c0 + (c1 - c0) * i / pre, a1 = c0 + (c1 - c0) * (i + 1) / pre;
        double b0 = p0 + (p1 - p0) * j / pre, b1 = p0 + (p1 - p0) * (j + 1) / pre;
        sum += adaptive(a0, a1, b0, b1, gauss(a0, a1, b0, b1), 0);
      }
    return sum;
  }

private:
  double gauss(double c0, double c1, double p0, double p1) const {
    static const double x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
    static const double w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
    double hc = (c1 - c0) / 2, mc = (c1 + c0) / 2, hp = (p1 - p0) / 2, mp = (p1 + p0) / 2, sum = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        sum += w[i] * w[j] * sampler_.pdf(mixture_, directionAt(mc + hc * x[i], mp + hp * x[j]), wo_);
    return sum * hc * hp;
  }
  double adaptive(double c0, double c1, double p0, double p1, double whole, int depth) {
    double cm = (c0 + c1) / 2, pm = (p0 + p1) / 2;
    double q[4] = {gauss(c0, cm, p0, pm), gauss(cm, c1, p0, pm), gauss(c0, cm, pm, p1), gauss(cm, c1, pm, p1)};
    double parts = q[0] + q[1] + q[2] + q[3];
    if (depth >= 7 || std::fabs(parts - whole) <= 1e-10 + 1e-7 * std::fabs(parts))
      return parts;
    return adaptive(c0, cm, p0, pm, q[0], depth + 1) + adaptive(cm, c1, p0, pm, q[1], depth + 1) +
           adaptive(c0, cm, pm, p1, q[2], depth + 1) + adaptive(cm, c1, pm, p1, q[3], depth + 1);
  }

  const Sampler &sampler_;
  const std::vector<MixtureComponent> &mixture_;
  Vec3d wo_;
};

} // namespace

double chiSquareSurvival(double x, unsigned k) {
  if (k == 0)
    return x > 0 ? 0 : 1;
  if (!(x > 0))
    return 1;
  if (std::isinf(x))
    return 0;
  double a = k / 2.0, half = x / 2;
  return half < a + 1 ? 1 - lowerSeries(a, half) : upperFraction(a, half);
}

double sidakSignificance(double alpha, unsigned tests) {
  return 1 - std::pow(1 - alpha, 1.0 / std::max(1u, tests));
}

SamplingCheckResult checkSampling(const Function &f, const SamplingPlan &plan, const std::vector<Vec3d> &params,
                                  const Vec3d &wo, const SamplingCheckOptions &options) {
  Sampler sampler(f, plan);
  Interpreter<double> eval(f);
  SamplingCheckResult out;
  out.strategy = plan.strategy();
  const std::vector<MixtureComponent> mixture = sampler.mixture(wo, params);
  const unsigned nc = options.cosThetaBins, np = options.phiBins, cells = nc * np;

  // Observed counts, and the albedo estimates of both strategies.
  std::vector<double> observed(cells + 1, 0); // the last: below the surface, or density 0
  std::mt19937_64 rng(options.seed);
  double sumS = 0, sumS2 = 0, sumC = 0, sumC2 = 0;
  auto luminanceOf = [&](const Vec3d &wi) {
    Vec3d v = eval.evaluate(wi, wo, params);
    return f.cosineIncluded ? rec709Luminance(v) : rec709Luminance(v) * wi[2];
  };
  for (size_t n = 0; n < options.samples; ++n) {
    double u1 = unitUniform(rng), u2 = unitUniform(rng);
    Vec3d wi = sampler.sampleDirection(mixture, u1, u2, wo);
    double density = sampler.pdf(mixture, wi, wo);
    double estimate = 0;
    if (!(wi[2] > 0) || !(density > 0)) {
      observed[cells] += 1;
    } else {
      unsigned ic = std::min(nc - 1, unsigned(wi[2] * nc));
      double phi = std::atan2(wi[1], wi[0]);
      if (phi < 0)
        phi += 2 * kPi;
      unsigned ip = std::min(np - 1, unsigned(phi / (2 * kPi) * np));
      observed[ic * np + ip] += 1;
      estimate = luminanceOf(wi) / density;
      out.aboveFraction += 1;
    }
    if (!std::isfinite(estimate))
      estimate = 0;
    sumS += estimate;
    sumS2 += estimate * estimate;
    // Cosine sampling of the same BRDF, from the same numbers.
    double r = std::sqrt(u1), c = std::sqrt(std::max(0.0, 1 - u1));
    Vec3d wc{r * std::cos(2 * kPi * u2), r * std::sin(2 * kPi * u2), c};
    double ec = c > 0 ? luminanceOf(wc) * kPi / c : 0;
    if (!std::isfinite(ec))
      ec = 0;
    sumC += ec;
    sumC2 += ec * ec;
  }
  const double N = double(options.samples);
  out.aboveFraction /= N;
  out.aboveSigma = std::sqrt(std::max(out.aboveFraction * (1 - out.aboveFraction), 1.0 / N) / N);
  out.albedoSampler = sumS / N;
  out.albedoCosine = sumC / N;
  out.varianceSampler = std::max(0.0, sumS2 / N - out.albedoSampler * out.albedoSampler);
  out.varianceCosine = std::max(0.0, sumC2 / N - out.albedoCosine * out.albedoCosine);

  // Expected counts from the density.
  CellIntegrator integrator(sampler, mixture, wo);
  std::vector<double> expected(cells + 1, 0);
  for (unsigned ic = 0; ic < nc; ++ic)
    for (unsigned ip = 0; ip < np; ++ip) {
      double mass = integrator.integrate(double(ic) / nc, double(ic + 1) / nc, 2 * kPi * ip / np,
                                         2 * kPi * (ip + 1) / np);
      expected[ic * np + ip] = mass * N;
      out.pdfIntegral += mass;
    }
  expected[cells] = std::max(0.0, 1 - out.pdfIntegral) * N;

  // Pool the cells expected to hold fewer than minimumExpected samples.
  double pooledObserved = 0, pooledExpected = 0;
  unsigned used = 0;
  for (size_t k = 0; k <= cells; ++k) {
    if (expected[k] < options.minimumExpected) {
      pooledObserved += observed[k];
      pooledExpected += expected[k];
      continue;
    }
    double d = observed[k] - expected[k];
    out.chiSquare += d * d / expected[k];
    ++used;
  }
  if (pooledExpected > 0 || pooledObserved > 0) {
    double d = pooledObserved - pooledExpected;
    out.chiSquare += pooledExpected > 0 ? d * d / pooledExpected : std::numeric_limits<double>::infinity();
    ++used;
  }
  out.degreesOfFreedom = used > 0 ? used - 1 : 0;
  out.pValue = chiSquareSurvival(out.chiSquare, out.degreesOfFreedom);
  return out;
}

std::vector<std::vector<Vec3d>> samplingParameterSets(const Function &f, const std::vector<Vec3d> &base) {
  std::vector<std::vector<Vec3d>> sets{base};
  for (double t : {0.25, 0.75}) {
    std::vector<Vec3d> set = base;
    for (size_t i = 0; i < f.params.size(); ++i)
      if (f.params[i].range && f.params[i].kind == ParamKind::Float) {
        double v = f.params[i].range->first + t * (f.params[i].range->second - f.params[i].range->first);
        set[i] = {v, v, v};
      }
    sets.push_back(set);
  }
  return sets;
}

bool SamplingReport::passed() const {
  for (const SamplingReportRow &row : rows)
    if (!row.chiSquarePassed || !row.integralPassed)
      return false;
  return true;
}

SamplingReport runSamplingReport(const Function &f, const std::vector<Vec3d> &params,
                                 const SamplingCheckOptions &options, unsigned totalTests) {
  SamplingReport report;
  SamplingPlan plan = planSampling(f);
  report.strategy = plan.strategy();
  report.remarks = plan.remarks;
  std::vector<std::vector<Vec3d>> sets = samplingParameterSets(f, params);
  const double thetas[] = {10, 45, 75};
  report.significance = sidakSignificance(0.01, totalTests ? totalTests : unsigned(sets.size() * 3));
  for (size_t s = 0; s < sets.size(); ++s)
    for (double theta : thetas) {
      const double t = theta * kPi / 180, phi = 30 * kPi / 180;
      const Vec3d wo{std::sin(t) * std::cos(phi), std::sin(t) * std::sin(phi), std::cos(t)};
      SamplingCheckOptions at = options;
      at.seed = options.seed + s * 7 + unsigned(theta);
      SamplingReportRow row;
      row.parameterSet = s;
      row.thetaDegrees = theta;
      row.result = checkSampling(f, plan, sets[s], wo, at);
      row.chiSquarePassed = row.result.pValue >= report.significance;
      row.integralPassed = std::fabs(row.result.pdfIntegral - row.result.aboveFraction) <=
                           5 * row.result.aboveSigma + 1e-4;
      for (size_t k = 1; k < plan.lobes.size(); ++k) {
        const Function &summand = plan.lobes[k].weight;
        SamplingCheckOptions fewer = at;
        fewer.samples = std::max<size_t>(1000, options.samples / 4);
        SamplingCheckResult alone = checkSampling(summand, planSampling(summand), sets[s], wo, fewer);
        row.lobeVarianceRatios.push_back(
            {plan.lobes[k].kind, alone.varianceSampler > 0 ? alone.varianceCosine / alone.varianceSampler : 1.0});
      }
      report.rows.push_back(std::move(row));
    }
  return report;
}

namespace {
std::string ratioText(double r) { return std::isfinite(r) ? fmt::format("{:.3g}", r) : "inf"; }
} // namespace

std::string formatSamplingReportText(const SamplingReport &report, const std::string &file) {
  std::string out = fmt::format("{}: sampling strategy {}\n", file, report.strategy);
  for (const Remark &remark : report.remarks)
    out += formatRemark(file, remark) + "\n";
  out += fmt::format("chi-square: significance {:.3g} per test (0.01 over {} tests, Sidak)\n", report.significance,
                     report.rows.size());
  out += "set  theta_o  chi2      dof  p        integral  above            var ratio  lobes alone\n";
  for (const SamplingReportRow &row : report.rows) {
    const SamplingCheckResult &r = row.result;
    std::string lobes;
    for (auto [kind, ratio] : row.lobeVarianceRatios)
      lobes += fmt::format("{}{} {}", lobes.empty() ? "" : ", ", lobeKindName(kind), ratioText(ratio));
    out += fmt::format("{:<4} {:<8} {:<9.1f} {:<4} {:<8.3g} {:<9.5f} {:.5f}+-{:.5f}  {:<10} {}{}\n", row.parameterSet,
                       row.thetaDegrees, r.chiSquare, r.degreesOfFreedom, r.pValue, r.pdfIntegral, r.aboveFraction,
                       r.aboveSigma,
                       ratioText(r.varianceSampler > 0 ? r.varianceCosine / r.varianceSampler : 1.0),
                       lobes.empty() ? "-" : lobes,
                       row.chiSquarePassed && row.integralPassed ? "" : "  FAILED");
  }
  out += report.passed() ? "sampling: passed\n" : "sampling: FAILED\n";
  return out;
}

std::string formatSamplingReportJson(const SamplingReport &report, const std::string &file) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["strategy"] = report.strategy;
  j["significance"] = report.significance;
  j["passed"] = report.passed();
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (const SamplingReportRow &row : report.rows) {
    const SamplingCheckResult &r = row.result;
    nlohmann::ordered_json o;
    o["parameter_set"] = row.parameterSet;
    o["theta_o"] = row.thetaDegrees;
    o["chi2"] = r.chiSquare;
    o["dof"] = r.degreesOfFreedom;
    o["p"] = r.pValue;
    o["pdf_integral"] = r.pdfIntegral;
    o["above_fraction"] = r.aboveFraction;
    o["above_sigma"] = r.aboveSigma;
    o["variance_sampler"] = r.varianceSampler;
    o["variance_cosine"] = r.varianceCosine;
    o["albedo_sampler"] = r.albedoSampler;
    o["albedo_cosine"] = r.albedoCosine;
    nlohmann::ordered_json lobes = nlohmann::ordered_json::array();
    for (auto [kind, ratio] : row.lobeVarianceRatios)
      lobes.push_back({{"lobe", lobeKindName(kind)}, {"variance_ratio", std::isfinite(ratio) ? ratio : 1e308}});
    o["lobes_alone"] = lobes;
    o["passed"] = row.chiSquarePassed && row.integralPassed;
    rows.push_back(o);
  }
  j["checks"] = rows;
  return j.dump(2) + "\n";
}

} // namespace brdf

#include "brdf/Furnace.h"
#include "brdf/Albedo.h"
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <random>

namespace brdf {

SampledAlbedo sampledAlbedo(const Function &f, Sampler &sampler, Interpreter<double> &eval, const Vec3d &wo,
                            const std::vector<Vec3d> &params, unsigned gridSide, std::uint64_t seed) {
  const std::vector<MixtureComponent> mixture = sampler.mixture(wo, params);
  std::mt19937_64 rng(seed);
  double sum = 0, sum2 = 0;
  size_t counted = 0, evaluated = 0;
  SampledAlbedo out;
  const unsigned n = gridSide;
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      double u1 = std::min((i + unitUniform(rng)) / n, 1 - 0x1p-53), u2 = std::min((j + unitUniform(rng)) / n, 1 - 0x1p-53);
      Vec3d wi = sampler.sampleDirection(mixture, u1, u2, wo);
      double density = sampler.pdf(mixture, wi, wo), x = 0;
      if (wi[2] > 0 && density > 0) {
        double l = rec709Luminance(eval.evaluate(wi, wo, params));
        x = (f.cosineIncluded ? l : l * wi[2]) / density;
        if (!std::isfinite(x)) {
          ++out.nonFinite;
          continue;
        }
        ++evaluated;
      }
      ++counted; // a direction below the surface contributes 0
      sum += x;
      sum2 += x * x;
    }
  if (evaluated == 0) { // no finite value of the BRDF at all: undefined, not 0
    out.albedo = out.sigma = NAN;
    return out;
  }
  const double count = double(counted), mean = sum / count;
  out.albedo = mean;
  out.sigma = std::sqrt(std::max(0.0, sum2 / count - mean * mean) / count);
  return out;
}

FurnaceReport runFurnace(const Function &f, const std::vector<Vec3d> &params, const FurnaceOptions &options) {
  FurnaceReport report;
  SamplingPlan plan = planSampling(f);
  report.strategy = plan.strategy();
  Sampler sampler(f, plan);
  Interpreter<double> eval(f);
  const char *labels[] = {"given parameters", "ranges at 1/4", "ranges at 3/4"};
  std::vector<std::vector<Vec3d>> sets = samplingParameterSets(f, params);
  const unsigned n = options.gridSide;
  for (size_t s = 0; s < sets.size(); ++s) {
    FurnaceCurve curve;
    curve.params = sets[s];
    curve.label = labels[s < 3 ? s : 2];
    for (double theta : options.thetaDegrees) {
      const double t = theta * 3.14159265358979323846 / 180;
      const Vec3d wo{std::sin(t), 0, std::cos(t)};
      SampledAlbedo a = sampledAlbedo(f, sampler, eval, wo, sets[s], n, 1000 * s + unsigned(theta));
      const bool finite = std::isfinite(a.albedo);
      const size_t nonFinite = a.nonFinite;
      FurnaceRow row{theta, a.albedo, a.sigma, nonFinite};
      curve.rows.push_back(row);
      report.nonFinite += nonFinite;
      double gain = finite ? (row.albedo - 1) / std::max(3 * row.sigma, 1e-12) : -1;
      if (gain > report.worstGain || report.worstWhere.empty()) {
        report.worstGain = gain;
        report.worstWhere = fmt::format("{}, theta_o {}", curve.label, theta);
      }
    }
    report.curves.push_back(std::move(curve));
  }
  return report;
}

std::string formatFurnaceText(const FurnaceReport &report, const std::string &file) {
  std::string out = fmt::format("{}: white furnace, E(theta_o) = integral of f_r cos theta_i (Rec. 709 luminance), "
                                "estimated with the sampler ({})\n",
                                file, report.strategy);
  auto endLine = [&out] {
    while (!out.empty() && out.back() == ' ')
      out.pop_back();
    out += "\n";
  };
  out += fmt::format("{:<9}", "theta_o");
  for (const FurnaceCurve &c : report.curves)
    out += fmt::format("{:<24}", c.label);
  endLine();
  for (size_t r = 0; r < report.curves.front().rows.size(); ++r) {
    out += fmt::format("{:<9}", report.curves.front().rows[r].thetaDegrees);
    for (const FurnaceCurve &c : report.curves)
      out += fmt::format("{:<24}", std::isfinite(c.rows[r].albedo)
                                       ? fmt::format("{:.5f} +- {:.5f}", c.rows[r].albedo, c.rows[r].sigma)
                                       : std::string("n/a (no finite sample)"));
    endLine();
  }
  if (report.nonFinite)
    out += fmt::format("non-finite: {} samples were NaN or Inf and are left out (brdf-check without --furnace says "
                       "where they begin)\n",
                       report.nonFinite);
  out += report.worstGain > 1 ? fmt::format("energy: E exceeds 1 by more than 3 sigma ({})\n", report.worstWhere)
                              : "energy: E <= 1 within 3 sigma everywhere\n";
  return out;
}

std::string formatFurnaceJson(const FurnaceReport &report, const std::string &file) {
  nlohmann::ordered_json j;
  j["file"] = file;
  j["strategy"] = report.strategy;
  j["definition"] = "E(theta_o) = integral over the hemisphere of f_r cos theta_i, Rec. 709 luminance";
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (const FurnaceCurve &c : report.curves) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const FurnaceRow &r : c.rows)
      rows.push_back({{"theta_o", r.thetaDegrees},
                      {"albedo", std::isfinite(r.albedo) ? nlohmann::ordered_json(r.albedo) : nlohmann::ordered_json()},
                      {"sigma", std::isfinite(r.sigma) ? nlohmann::ordered_json(r.sigma) : nlohmann::ordered_json()},
                      {"non_finite", r.nonFinite}});
    curves.push_back({{"parameters", c.label}, {"rows", rows}});
  }
  j["curves"] = curves;
  j["energy_gain"] = report.worstGain > 1;
  j["non_finite"] = report.nonFinite;
  return j.dump(2) + "\n";
}

std::vector<PlotCurve> furnaceCurves(const FurnaceReport &report) {
  std::vector<PlotCurve> out;
  for (const FurnaceCurve &c : report.curves) {
    PlotCurve curve;
    curve.label = c.label;
    for (const FurnaceRow &r : c.rows) {
      curve.x.push_back(r.thetaDegrees);
      curve.y.push_back(r.albedo);
    }
    out.push_back(std::move(curve));
  }
  return out;
}

} // namespace brdf

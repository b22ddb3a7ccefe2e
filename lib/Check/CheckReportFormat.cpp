// brdf-check's report. The text is built with {fmt}; the JSON with
// nlohmann's ordered_json, so keys keep the documented order.
#include "brdf/CheckReportFormat.h"
#include "brdf/JsonText.h"
#include "brdf/NumberFormat.h"
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

namespace brdf {

namespace {

// Said where a statistic has nothing to be computed from.
const char *const kUndefined = "n/a (no finite samples)";

// ", N non-finite" when there are any.
std::string nonFiniteNote(size_t count) { return count ? fmt::format(", {} non-finite", count) : std::string(); }

class TextReport {
public:
  template <class... Args> void line(fmt::format_string<Args...> format, Args &&...args) {
    fmt::format_to(std::back_inserter(out_), format, std::forward<Args>(args)...);
    out_ += '\n';
  }
  void origin(const ProblemOrigin &o) {
    line("  line {}: {}: {} evaluations, e.g. {}", o.line, o.cause, o.count, o.example);
  }
  void error(const char *label, const ErrorStats &e) {
    if (!e.defined()) {
      line("  {}{}{}", label, kUndefined, nonFiniteNote(e.nonFinite));
      return;
    }
    line("  {}max {:.3g} ({:.3g} ulps), mean {:.3g} ({:.3g} ulps) over {} values{}", label, e.maxRelative, e.maxUlps,
         e.meanRelative, e.meanUlps, e.compared, nonFiniteNote(e.nonFinite));
    if (!e.worst.empty() && e.maxRelative > 0)
      line("      worst at {}", e.worst);
  }
  std::string take() { return std::move(out_); }

private:
  std::string out_;
};

void albedoLines(TextReport &t, const CheckReport &r, const CheckReportContext &c) {
  t.line("  directional albedo {}, for O at azimuth 0; {} stratified cosine-weighted samples per angle (estimate +- "
         "sigma):",
         kAlbedoDefinition, c.albedoSamples);
  for (const AlbedoEstimate &a : r.physics.albedo) {
    std::string text = fmt::format("    theta_o {}: ", formatShortest(a.thetaDegrees));
    bool gain = false;
    if (a.defined()) {
      for (int k = 0; k < 3; ++k) {
        text += fmt::format("{}{} {:.3g} +- {:.3g}", k ? ", " : "", "rgb"[k], a.albedo[k], a.sigma[k]);
        gain |= a.albedo[k] > 1 + 3 * a.sigma[k];
      }
      text += fmt::format("; luminance {:.3g} +- {:.3g}", a.luminance, a.luminanceSigma);
    } else {
      text += kUndefined;
    }
    t.line("{}{}{}", text, gain ? "  > 1: energy gain" : "",
           a.nonFinite ? fmt::format("  ({} non-finite samples left out)", a.nonFinite) : "");
  }
  if (!r.physics.albedoDefined)
    t.line("  max albedo {}", kUndefined);
  else
    t.line("  max albedo {:.3g} (the largest channel){}", r.physics.maxAlbedo,
           r.physics.energyGain ? ": gains energy (some albedo > 1 + 3 sigma)" : ": no energy gain");
}

void verdictLine(TextReport &t, const CheckReport &r, const CheckReportContext &c, const CheckVerdict &v) {
  std::vector<std::string> failures;
  if (v.nonFinite)
    failures.push_back(fmt::format("{} of {} evaluations are NaN or Inf{}", v.nonFinite, r.stress.evaluations,
                                   c.level == "-O0" ? " (-O2 guards them)" : ""));
  if (v.differsFromSource)
    failures.push_back(
        "the compiled program differs from the source where the BRDF is defined: " +
        (r.againstSource.nonFinite
             ? fmt::format("{} values non-finite where the source is finite", r.againstSource.nonFinite)
             : fmt::format("max relative error {:.3g} > bound {:.3g}, at {}", r.againstSource.maxRelative,
                           r.againstSourceBound, r.againstSource.worst)));
  if (v.energyFails)
    failures.push_back("energy gain (--strict-energy)");
  if (!failures.empty())
    t.line("verdict: FAIL: {}", fmt::join(failures, "; "));
  else
    t.line("verdict: PASS: no NaN or Inf in {} evaluations{}{}", r.stress.evaluations,
           r.comparedWithSource ? fmt::format(", within {:.3g} of the source", r.againstSourceBound) : "",
           r.physics.energyGain ? "; albedo exceeds 1 (reported above)" : "");
  // A PASS under a large float or fp16 error reads like a contradiction:
  // say which figures the verdict stands on.
  t.line("  (the verdict judges NaN and Inf on the stress set{}{}; the float, long double and fp16 errors, "
         "reciprocity and albedo are measurements)",
         r.comparedWithSource ? " and the compiled program against the source" : "",
         c.strictEnergy ? " and energy (--strict-energy)" : "");
}

} // namespace

CheckVerdict checkVerdict(const CheckReport &r, const CheckReportContext &context) {
  CheckVerdict v;
  v.nonFinite = r.stress.nan + r.stress.positiveInf + r.stress.negativeInf;
  v.differsFromSource = r.differsFromSource();
  v.energyFails = context.strictEnergy && r.physics.energyGain;
  return v;
}

std::string formatCheckReportText(const CheckReport &r, const CheckReportContext &c) {
  CheckVerdict v = checkVerdict(r, c);
  TextReport t;
  t.line("brdf-check: {} at {} ({} instructions)", c.file, c.level, c.instructions);
  t.line("stress set: {} direction pairs x {} parameter configurations = {} evaluations", r.stress.pairs,
         r.stress.configurations, r.stress.evaluations);
  t.line("  NaN {}, +Inf {}, -Inf {}, negative {}, above 1e8 {}", r.stress.nan, r.stress.positiveInf,
         r.stress.negativeInf, r.stress.negative, r.stress.huge);
  for (const ProblemOrigin &o : r.stress.origins)
    t.origin(o);
  t.line("precision (relative; values below 1e-6 of the peak count against that floor; measured, not judged, "
         "but for the line against the source):");
  t.error("float vs double:       ", r.floatVsDouble);
  t.error("  ...non-degenerate:   ", r.floatVsDoubleNonDegenerate);
  t.error("float vs long double:  ", r.floatVsLongDouble);
  t.error("double vs long double: ", r.doubleVsLongDouble);
  t.error("compiled (double) vs the source (long double), non-degenerate: ", r.againstSource);
  t.line("      bound {:.3g} ({}): {}", r.againstSourceBound, c.boundReason,
         v.differsFromSource ? "EXCEEDED" : "within");
  t.line("physics (at the configuration checked):");
  t.line("  non-negativity: {} of {} evaluations above the horizon are negative", r.physics.negative,
         r.physics.pointsAboveHorizon);
  t.line("  reciprocity (reported, not required): max |f(I,O) - f(O,I)| = {:.3g}, relative {:.3g}{}",
         r.physics.reciprocityMax, r.physics.reciprocityRelative,
         r.physics.reciprocityMax > 0 ? ", at " + r.physics.reciprocityWorst : "");
  albedoLines(t, r, c);
  if (c.halfPrecision) {
    t.line("fp16 (mediump) simulation (measured, not judged):");
    t.error("fp16 vs double (non-degenerate points): ", r.half.error);
    t.line("  {} of {} evaluations non-finite in fp16 where double is finite", r.half.nonFinite, r.half.evaluations);
    for (const ProblemOrigin &o : r.half.breaks)
      t.origin(o);
    for (const std::string &s : r.half.parameterFloors)
      t.line("  {}", s);
    if (!r.half.breaks.empty())
      t.line("  (brdf-opt --precision=fp16 -O2 rewrites 1 - dot(u,v)^2 as |u x v|^2 and sizes the guards for fp16)");
  }
  if (r.gpuChecked) {
    t.line("GPU builtins (each operation off by what the GLSL 4.60/Vulkan and WGSL precision tables allow, "
           "{} sign patterns a point; measured, not judged):", c.gpuTrials);
    t.error("GPU vs double (non-degenerate points): ", r.gpu);
    if (r.gpuCoarseBuiltins)
      t.line("  acos, asin, atan and atan2 may be 4096 ulp off on a GPU, sin and cos 4.9e-4; --precise-math "
             "replaces them by the project's expansions (within 2.2e-8)");
  }
  verdictLine(t, r, c, v);
  return t.take();
}

std::string formatCheckReportJson(const CheckReport &r, const CheckReportContext &c) {
  using nlohmann::ordered_json;
  CheckVerdict v = checkVerdict(r, c);
  auto origins = [](const std::vector<ProblemOrigin> &list) {
    ordered_json a = ordered_json::array();
    for (const ProblemOrigin &o : list)
      a.push_back({{"line", o.line}, {"cause", o.cause}, {"count", o.count}, {"example", o.example}});
    return a;
  };
  // An undefined statistic is null (JSON has no NaN).
  auto statistic = [](bool defined, double x) { return defined ? ordered_json(x) : ordered_json(nullptr); };
  auto error = [&](const ErrorStats &e) {
    return ordered_json{{"max_relative", statistic(e.defined(), e.maxRelative)},
                        {"mean_relative", statistic(e.defined(), e.meanRelative)},
                        {"max_ulps", statistic(e.defined(), e.maxUlps)},
                        {"mean_ulps", statistic(e.defined(), e.meanUlps)}, {"compared", e.compared},
                        {"non_finite", e.nonFinite}, {"worst", e.worst}};
  };
  ordered_json albedo = ordered_json::array();
  for (const AlbedoEstimate &a : r.physics.albedo) {
    auto value = [&](double x, double sigma) {
      return ordered_json{{"albedo", statistic(a.defined(), x)}, {"sigma", statistic(a.defined(), sigma)}};
    };
    albedo.push_back({{"theta", a.thetaDegrees},
                      {"r", value(a.albedo[0], a.sigma[0])},
                      {"g", value(a.albedo[1], a.sigma[1])},
                      {"b", value(a.albedo[2], a.sigma[2])},
                      {"luminance", value(a.luminance, a.luminanceSigma)},
                      {"samples", a.samples},
                      {"non_finite", a.nonFinite}});
  }
  ordered_json againstSource = error(r.againstSource);
  againstSource["bound"] = r.againstSourceBound;
  againstSource["within_bound"] = !v.differsFromSource;
  ordered_json j = {
      {"file", c.file},
      {"level", c.level},
      {"instructions", c.instructions},
      {"stress", {{"pairs", r.stress.pairs}, {"configurations", r.stress.configurations},
                  {"evaluations", r.stress.evaluations}, {"nan", r.stress.nan}, {"positive_inf", r.stress.positiveInf},
                  {"negative_inf", r.stress.negativeInf}, {"negative", r.stress.negative}, {"huge", r.stress.huge},
                  {"origins", origins(r.stress.origins)}}},
      {"precision", {{"float_vs_double", error(r.floatVsDouble)},
                     {"float_vs_double_non_degenerate", error(r.floatVsDoubleNonDegenerate)},
                     {"against_source", againstSource}, {"float_vs_long_double", error(r.floatVsLongDouble)},
                     {"double_vs_long_double", error(r.doubleVsLongDouble)}}},
      {"physics", {{"points_above_horizon", r.physics.pointsAboveHorizon}, {"negative", r.physics.negative},
                   {"reciprocity_max", r.physics.reciprocityMax}, {"reciprocity_relative", r.physics.reciprocityRelative},
                   {"reciprocity_worst", r.physics.reciprocityWorst}, {"albedo_definition", kAlbedoDefinition},
                   {"albedo", albedo}, {"max_albedo", statistic(r.physics.albedoDefined, r.physics.maxAlbedo)},
                   {"energy_gain", r.physics.energyGain}}},
  };
  if (c.halfPrecision)
    j["fp16"] = {{"error", error(r.half.error)}, {"non_finite", r.half.nonFinite}, {"evaluations", r.half.evaluations},
                 {"breaks", origins(r.half.breaks)}, {"parameter_floors", r.half.parameterFloors}};
  if (r.gpuChecked)
    j["gpu"] = {{"error", error(r.gpu)}, {"trials", c.gpuTrials}, {"coarse_builtins", r.gpuCoarseBuiltins}};
  j["verdict"] = v.failed() ? "fail" : "pass";
  return jsonText(j);
}

} // namespace brdf

// brdf-check: stress and physics tests of one BRDF as compiled at the given
// level. See docs/tools/brdf-check.md; the measurements live in lib/Check.
#include "brdf/Albedo.h"
#include "brdf/ModuleLoader.h"
#include "brdf/JsonText.h"
#include "brdf/NumberFormat.h"
#include "brdf/NumericCheck.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-check [-O...|-passes=LIST] [--samples=N] [--json] [--strict-energy] [--against=SOURCE]\n"
    "                  [--param NAME=VALUE]... INPUT\n"
    "\n"
    "Evaluates a BRDF (.brdf or .bir), as compiled by the pipeline given (-O0, the\n"
    "default, is the source unguarded), on a stress set of degenerate directions and\n"
    "parameter extremes; reports NaN and Inf by the source line they began at, float\n"
    "against double and long double, the compiled program against its source, fp16\n"
    "(mediump) breakage, non-negativity, reciprocity and directional albedo. Exits 1\n"
    "when it finds NaN or Inf, or when the compiled program differs from the source\n"
    "where the BRDF is defined by more than 1e-6 relative (E with --max-rel-error=E).\n"
    "\n"
    "options:\n"
    "  --against=SOURCE      the source INPUT was compiled from, to compare with\n"
    "                        (default: INPUT as written)\n"
    "  --samples=N           albedo samples per angle (default 4096)\n"
    "  --json                print the report as JSON\n"
    "  --strict-energy       also exit 1 when some albedo exceeds 1 by more than 3 sigma\n"
    "  --no-fp16             skip the fp16 simulation\n"
    "  --progress            show progress on stderr (default: when stderr is a terminal)\n"
    "  --param NAME=VALUE    the configuration to check and vary (a colour: NAME=r,g,b)\n";

// Said where a statistic has nothing to be computed from.
static const char *const kUndefined = "n/a (no finite samples)";

// Three significant digits: enough to read a figure, few enough to compare.
static std::string sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *flag : {"--json", "--strict-energy", "--no-fp16", "--progress"})
    specs.push_back({flag, false});
  specs.push_back({"--samples", true});
  specs.push_back({"--against", true});
  specs.push_back({"--param", true, true});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-check", error);
  if (handleInfoOptions(cl, "brdf-check", std::string(kUsage) + pipelineOptionHelp()))
    return 0;
  if (cl.positional().size() != 1)
    return fail("brdf-check", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  CheckOptions options;
  if (auto samples = cl.value("--samples")) {
    unsigned n = 0;
    auto [ptr, ec] = std::from_chars(samples->data(), samples->data() + samples->size(), n);
    if (ec != std::errc() || ptr != samples->data() + samples->size() || n < 4 || n > 100000000)
      return fail("brdf-check", "--samples wants a whole number from 4 to 100000000, not '" + *samples + "'");
    options.albedoSamples = n;
  }
  options.halfPrecision = !cl.has("--no-fp16");
  PassOptions passOptions;
  if (std::string error = passOptionsFromCommandLine(cl, passOptions); !error.empty())
    return fail("brdf-check", error);
  options.sourceBound = std::max(kSourceAgreementBound, passOptions.maxRelativeError);
  LoadedModule m = loadModule(cl.positional()[0], std::cerr);
  if (!m.function)
    return 1;
  // The source, to measure what the pipeline changed: INPUT as written, or
  // --against's file; with the meaning --bind and --fresnel choose.
  auto against = cl.value("--against");
  std::ostringstream quiet;
  LoadedModule source = against ? loadModule(*against, std::cerr) : loadModule(cl.positional()[0], quiet);
  if (!source.function)
    return 1;
  if (std::string error = applyChosenMeaning(cl, *source.function); !error.empty())
    return fail("brdf-check", error);
  if (std::string error = runPipelineFromCommandLine(cl, *m.function); !error.empty())
    return fail("brdf-check", error);
  if (against)
    for (const Parameter &p : m.function->params) {
      int j = source.function->findParam(p.name);
      if (j < 0 || source.function->params[size_t(j)].kind != p.kind)
        return fail("brdf-check", "--against: " + *against + (j < 0 ? " has no parameter '" : " declares '") +
                                      p.name + (j < 0 ? "' that " : "' with another type than ") +
                                      cl.positional()[0] + " has: is it the program's source?");
    }
  const Function &f = *m.function;
  std::vector<Vec3d> params = defaultParamValues(f);
  if (std::string error = applyParamOverrides(f, cl.values("--param"), params); !error.empty())
    return fail("brdf-check", error);
  if (cl.has("--progress") || isatty(2))
    options.progress = [](double done, const char *stage) {
      int width = 30, filled = int(done * width);
      std::cerr << "\rbrdf-check: [" << std::string(size_t(filled), '=') << std::string(size_t(width - filled), ' ')
                << "] " << int(done * 100) << "% " << stage << "   " << (done >= 1 ? "\n" : "") << std::flush;
    };

  CheckReport r = runNumericCheck(f, params, options, source.function.get());
  std::string level = "-O" + cl.value("-O").value_or("0");
  bool energyFails = cl.has("--strict-energy") && r.physics.energyGain;
  size_t nonFinite = r.stress.nan + r.stress.positiveInf + r.stress.negativeInf;
  bool differs = r.differsFromSource();
  std::string boundReason = passOptions.maxRelativeError > kSourceAgreementBound ? "the --max-rel-error budget"
                                                                                  : "no approximation asked for";
  std::string out;
  if (cl.has("--json")) {
    using nlohmann::ordered_json;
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
    againstSource["within_bound"] = !differs;
    ordered_json j = {
        {"file", f.sourceFile},
        {"level", level},
        {"instructions", f.body.size()},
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
    if (options.halfPrecision)
      j["fp16"] = {{"error", error(r.half.error)}, {"non_finite", r.half.nonFinite}, {"evaluations", r.half.evaluations},
                   {"breaks", origins(r.half.breaks)}, {"parameter_floors", r.half.parameterFloors}};
    j["verdict"] = nonFinite == 0 && !differs && !energyFails ? "pass" : "fail";
    out = jsonText(j);
  } else {
    auto line = [&](const std::string &s) { out += s + "\n"; };
    auto origin = [&](const ProblemOrigin &o) {
      line("  line " + std::to_string(o.line) + ": " + o.cause + ": " + std::to_string(o.count) + " evaluations, e.g. " +
           o.example);
    };
    auto error = [&](const char *label, const ErrorStats &e) {
      if (!e.defined()) {
        line(std::string("  ") + label + kUndefined +
             (e.nonFinite ? ", " + std::to_string(e.nonFinite) + " non-finite" : ""));
        return;
      }
      line(std::string("  ") + label + "max " + sci(e.maxRelative) + " (" + sci(e.maxUlps) + " ulps), mean " +
           sci(e.meanRelative) + " (" + sci(e.meanUlps) + " ulps) over " + std::to_string(e.compared) + " values" +
           (e.nonFinite ? ", " + std::to_string(e.nonFinite) + " non-finite" : ""));
      if (!e.worst.empty() && e.maxRelative > 0)
        line("      worst at " + e.worst);
    };
    line("brdf-check: " + f.sourceFile + " at " + level + " (" + std::to_string(f.body.size()) + " instructions)");
    line("stress set: " + std::to_string(r.stress.pairs) + " direction pairs x " + std::to_string(r.stress.configurations) +
         " parameter configurations = " + std::to_string(r.stress.evaluations) + " evaluations");
    line("  NaN " + std::to_string(r.stress.nan) + ", +Inf " + std::to_string(r.stress.positiveInf) + ", -Inf " +
         std::to_string(r.stress.negativeInf) + ", negative " + std::to_string(r.stress.negative) + ", above 1e8 " +
         std::to_string(r.stress.huge));
    for (const ProblemOrigin &o : r.stress.origins)
      origin(o);
    line("precision (relative; values below 1e-6 of the peak count against that floor):");
    error("float vs double:       ", r.floatVsDouble);
    error("  ...non-degenerate:   ", r.floatVsDoubleNonDegenerate);
    error("float vs long double:  ", r.floatVsLongDouble);
    error("double vs long double: ", r.doubleVsLongDouble);
    error("compiled (double) vs the source (long double), non-degenerate: ", r.againstSource);
    line("      bound " + sci(r.againstSourceBound) + " (" + boundReason + "): " +
         (differs ? "EXCEEDED" : "within"));
    line("physics (at the configuration checked):");
    line("  non-negativity: " + std::to_string(r.physics.negative) + " of " + std::to_string(r.physics.pointsAboveHorizon) +
         " evaluations above the horizon are negative");
    line("  reciprocity (reported, not required): max |f(I,O) - f(O,I)| = " + sci(r.physics.reciprocityMax) +
         ", relative " + sci(r.physics.reciprocityRelative) +
         (r.physics.reciprocityMax > 0 ? ", at " + r.physics.reciprocityWorst : ""));
    line("  directional albedo " + std::string(kAlbedoDefinition) + ", for O at azimuth 0; " +
         std::to_string(options.albedoSamples) + " stratified cosine-weighted samples per angle (estimate +- sigma):");
    for (const AlbedoEstimate &a : r.physics.albedo) {
      std::string text = "    theta_o " + formatShortest(a.thetaDegrees) + ": ";
      bool gain = false;
      if (a.defined()) {
        for (int k = 0; k < 3; ++k) {
          text += std::string(k ? ", " : "") + "rgb"[k] + " " + sci(a.albedo[k]) + " +- " + sci(a.sigma[k]);
          gain |= a.albedo[k] > 1 + 3 * a.sigma[k];
        }
        text += "; luminance " + sci(a.luminance) + " +- " + sci(a.luminanceSigma);
      } else {
        text += kUndefined;
      }
      line(text + (gain ? "  > 1: energy gain" : "") +
           (a.nonFinite ? "  (" + std::to_string(a.nonFinite) + " non-finite samples left out)" : ""));
    }
    if (!r.physics.albedoDefined)
      line(std::string("  max albedo ") + kUndefined);
    else
      line("  max albedo " + sci(r.physics.maxAlbedo) + " (the largest channel)" +
           (r.physics.energyGain ? ": gains energy (some albedo > 1 + 3 sigma)" : ": no energy gain"));
    if (options.halfPrecision) {
      line("fp16 (mediump) simulation:");
      error("fp16 vs double (non-degenerate points): ", r.half.error);
      line("  " + std::to_string(r.half.nonFinite) + " of " + std::to_string(r.half.evaluations) +
           " evaluations non-finite in fp16 where double is finite");
      for (const ProblemOrigin &o : r.half.breaks)
        origin(o);
      for (const std::string &s : r.half.parameterFloors)
        line("  " + s);
      if (!r.half.breaks.empty())
        line("  (brdf-opt --precision=fp16 -O2 rewrites 1 - dot(u,v)^2 as |u x v|^2 and sizes the guards for fp16)");
    }
    std::vector<std::string> failures;
    if (nonFinite)
      failures.push_back(std::to_string(nonFinite) + " of " + std::to_string(r.stress.evaluations) +
                         " evaluations are NaN or Inf" + (level == "-O0" ? " (-O2 guards them)" : ""));
    if (differs)
      failures.push_back(
          "the compiled program differs from the source where the BRDF is defined: " +
          (r.againstSource.nonFinite ? std::to_string(r.againstSource.nonFinite) + " values non-finite where the source is finite"
                                     : "max relative error " + sci(r.againstSource.maxRelative) + " > bound " +
                                           sci(r.againstSourceBound) + ", at " + r.againstSource.worst));
    if (energyFails)
      failures.push_back("energy gain (--strict-energy)");
    if (!failures.empty()) {
      std::string text = "verdict: FAIL: ";
      for (size_t i = 0; i < failures.size(); ++i)
        text += (i ? "; " : "") + failures[i];
      line(text);
    } else {
      line("verdict: PASS: no NaN or Inf in " + std::to_string(r.stress.evaluations) + " evaluations" +
           (r.comparedWithSource ? ", within " + sci(r.againstSourceBound) + " of the source" : "") +
           (r.physics.energyGain ? "; albedo exceeds 1 (reported above)" : ""));
    }
  }
  if (std::string e = writeFileAtomically("-", out); !e.empty())
    return fail("brdf-check", e);
  return nonFinite || differs || energyFails ? 1 : 0;
}

int main(int argc, char **argv) { return runTool("brdf-check", argc, argv, toolMain); }

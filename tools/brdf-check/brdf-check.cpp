// brdf-check: stress and physics tests of one BRDF as compiled at the given
// level. See docs/tools/brdf-check.md; the measurements live in lib/Check.
#include "brdf/CheckCommandLine.h"
#include "brdf/CheckReportFormat.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Furnace.h"
#include "brdf/SamplingCheck.h"
#include <cstdlib>
#include "brdf/ToolSupport.h"
#include <iostream>
#include <sstream>
#include <unistd.h>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-check [-O...|-passes=LIST] [--samples=N] [--json] [--strict-energy] [--against=SOURCE]\n"
    "                  [--param NAME=VALUE]... [--sampling [--sampling-samples=N] | --furnace] INPUT\n"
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
    "  --param NAME=VALUE    the configuration to check and vary (a colour: NAME=r,g,b)\n"
    "  --sampling            check the importance sampler instead (docs/sampling.md): chi-square\n"
    "                        of sample() against pdf(), pdf's integral, variance against cosine\n"
    "                        sampling, at 3 parameter sets and 3 angles; exits 1 when one fails\n"
    "  --sampling-samples=N  directions drawn per sampling check (default 200000)\n"
    "  --furnace             print the white-furnace albedo E(theta_o) instead, per parameter\n"
    "                        set, estimated with the sampler; with --strict-energy exits 1\n"
    "                        where E exceeds 1 by more than 3 sigma (brdf-plot --kind=furnace\n"
    "                        draws it)\n";

// brdf-check --sampling: the sampler's report, and its verdict.
static int checkSampler(const CommandLine &cl, const Function &f, const std::vector<Vec3d> &params) {
  SamplingCheckOptions options;
  if (auto n = cl.value("--sampling-samples")) {
    char *end = nullptr;
    unsigned long long count = std::strtoull(n->c_str(), &end, 10);
    if (n->empty() || *end != 0 || count < 1000 || count > 100000000)
      return fail("brdf-check", "--sampling-samples takes a whole number from 1000 to 100000000, not '" + *n + "'");
    options.samples = size_t(count);
  }
  SamplingReport report = runSamplingReport(f, params, options);
  const std::string file = f.sourceFile.empty() ? f.name : f.sourceFile;
  std::string out = cl.has("--json") ? formatSamplingReportJson(report, file) : formatSamplingReportText(report, file);
  if (Status written = writeFileAtomically("-", out); !written)
    return fail("brdf-check", written.error());
  return report.passed() ? 0 : 1;
}

// brdf-check --furnace: E(theta_o) per parameter set.
static int checkFurnace(const CommandLine &cl, const Function &f, const std::vector<Vec3d> &params) {
  FurnaceReport report = runFurnace(f, params);
  const std::string file = f.sourceFile.empty() ? f.name : f.sourceFile;
  std::string out = cl.has("--json") ? formatFurnaceJson(report, file) : formatFurnaceText(report, file);
  if (Status written = writeFileAtomically("-", out); !written)
    return fail("brdf-check", written.error());
  return cl.has("--strict-energy") && report.worstGain > 1 ? 1 : 0;
}

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *flag : {"--json", "--strict-energy", "--no-fp16", "--progress", "--sampling", "--furnace"})
    specs.push_back({flag, false});
  for (const char *name : {"--samples", "--against", "--sampling-samples"})
    specs.push_back({name, true});
  specs.push_back({"--param", true, true});
  int status;
  auto cl = parseToolCommandLine("brdf-check", argc, argv, specs, std::string(kUsage) + pipelineOptionHelp(), status);
  if (!cl)
    return status;
  std::string input, error = singleInput(*cl, input).error();
  if (error.empty() && cl->has("--sampling") && cl->has("--furnace"))
    error = "--sampling and --furnace are two reports: give one";
  CheckOptions options;
  PassOptions passOptions;
  if (error.empty())
    error = checkOptionsFromCommandLine(*cl, options, passOptions).error();
  if (!error.empty())
    return fail("brdf-check", error);
  if (cl->has("--progress") || isatty(2))
    options.progress = progressBar("brdf-check");
  LoadedModule m = loadModule(input, std::cerr);
  if (!m.function)
    return 1;
  // The source, to measure what the pipeline changed: INPUT as written, or
  // --against's file; with the meaning --bind and --fresnel choose.
  auto against = cl->value("--against");
  std::ostringstream quiet;
  LoadedModule source = against ? loadModule(*against, std::cerr) : loadModule(input, quiet);
  if (!source.function)
    return 1;
  std::vector<Vec3d> params;
  if (error = applyChosenMeaning(*cl, *source.function).error(); error.empty())
    error = runPipelineFromCommandLine(*cl, *m.function).error();
  if (error.empty() && against)
    error = checkAgainstSource(*m.function, *source.function, input, *against).error();
  if (error.empty()) {
    params = defaultParamValues(*m.function); // after --bind, which removes some
    error = applyParamOverrides(*m.function, cl->values("--param"), params).error();
  }
  if (!error.empty())
    return fail("brdf-check", error);

  if (cl->has("--sampling"))
    return checkSampler(*cl, *m.function, params);
  if (cl->has("--furnace"))
    return checkFurnace(*cl, *m.function, params);

  CheckReport r = runNumericCheck(*m.function, params, options, source.function.get());
  CheckReportContext context{m.function->sourceFile, "-O" + cl->value("-O").value_or("0"), m.function->body.size(),
                             options.albedoSamples, options.halfPrecision, cl->has("--strict-energy"),
                             passOptions.maxRelativeError > kSourceAgreementBound ? "the --max-rel-error budget"
                                                                                  : "no approximation asked for"};
  std::string out = cl->has("--json") ? formatCheckReportJson(r, context) : formatCheckReportText(r, context);
  if (error = writeFileAtomically("-", out).error(); !error.empty())
    return fail("brdf-check", error);
  return checkVerdict(r, context).failed() ? 1 : 0;
}

int main(int argc, char **argv) { return runTool("brdf-check", argc, argv, toolMain); }

// brdf-eval: the reference interpreter on the command line. Reads lines of
// six numbers (wi, wo in the local frame; unit vectors) or, with --angles,
// four angles, and prints "r g b" for each, with 17 significant digits. See
// docs/tools/brdf-eval.md.
#include "brdf/Interpreter.h"
#include "brdf/Derivative.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include "brdf/OutputFile.h"
#include "brdf/DirectionList.h"
#include "brdf/ToolSupport.h"
#include "brdf/Sampler.h"
#include <charconv>
#include <iostream>
#include <optional>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-eval [-O...|-passes=LIST] [--param NAME=VALUE]... [--dirs FILE] [--normalize|--angles] INPUT\n"
    "\n"
    "Evaluates a BRDF (.brdf or .bir) in double precision. Each input line holds six\n"
    "numbers, wi.x wi.y wi.z wo.x wo.y wo.z, two unit vectors in the local frame\n"
    "(N = +z, T = +x, B = +y); blank lines and lines starting with '#' are skipped.\n"
    "Prints one line 'r g b' per input line, each with 17 significant digits.\n"
    "\n"
    "options:\n"
    "  --dirs FILE           read the directions from FILE (default: standard input)\n"
    "  --normalize           normalise the vectors (default: a vector whose length is\n"
    "                        not 1 within 1e-6 is an error)\n"
    "  --angles              read four angles in degrees per line instead,\n"
    "                        theta_i phi_i theta_o phi_o: theta from N, phi from T toward B\n"
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n"
    "  --sample U1,U2        importance-sample the BRDF (docs/sampling.md): each line\n"
    "                        holds wo alone (wo.x wo.y wo.z, or theta_o phi_o with\n"
    "                        --angles); prints 'wi.x wi.y wi.z pdf r g b' for the\n"
    "                        direction (U1, U2) in [0, 1)^2 maps to\n"
    "  --pdf                 print the sampler's density of wi for each line's pair\n"
    "                        instead of the value\n"
    "  --gradient[=a,b]      also print the value's derivatives with respect to these\n"
    "                        parameters (default: all; docs/derivatives.md): after 'r g b',\n"
    "                        three numbers per partial, in the order a first line\n"
    "                        '# r g b NAME...' gives (a colour's partials are NAME.r ...)\n";

// "U1,U2", each in [0, 1).
static Status parseUnitSquarePoint(const std::string &text, double u[2]) {
  size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    return failure("--sample takes U1,U2 (two numbers in [0, 1)), not '" + text + "'");
  for (int k = 0; k < 2; ++k) {
    std::string part = k == 0 ? text.substr(0, comma) : text.substr(comma + 1);
    auto r = std::from_chars(part.data(), part.data() + part.size(), u[k]);
    if (r.ec != std::errc() || r.ptr != part.data() + part.size() || !(u[k] >= 0 && u[k] < 1))
      return failure("--sample: '" + part + "' is not a number in [0, 1)");
  }
  return {};
}

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  specs.push_back({"--dirs", true});
  specs.push_back({"--normalize", false});
  specs.push_back({"--angles", false});
  specs.push_back({"--param", true, true});
  specs.push_back({"--sample", true});
  specs.push_back({"--pdf", false});
  int status;
  auto cl = parseToolCommandLine("brdf-eval", argc, argv, specs, std::string(kUsage) + pipelineOptionHelp(), status);
  if (!cl)
    return status;
  std::string input, error = singleInput(*cl, input).error();
  DirectionListOptions options;
  options.angles = cl->has("--angles");
  options.normalize = cl->has("--normalize");
  auto sampleAt = cl->value("--sample");
  options.outgoingOnly = sampleAt.has_value();
  double u[2] = {0, 0};
  if (sampleAt)
    error = parseUnitSquarePoint(*sampleAt, u).error();
  if (error.empty() && sampleAt && cl->has("--pdf"))
    error = "--sample prints each sample's pdf already: use --sample or --pdf, not both";
  auto dirsPath = cl->value("--dirs");
  if (error.empty() && options.angles && options.normalize)
    error = "--angles gives unit vectors already: use --angles or --normalize, not both";
  if (error.empty() && input == "-" && (!dirsPath || *dirsPath == "-"))
    error = "standard input cannot hold both the BRDF and the directions: give --dirs FILE";
  if (!error.empty())
    return fail("brdf-eval", error);

  LoadedModule m = loadModule(input, std::cerr);
  if (!m.function)
    return 1;
  std::vector<DirectionPair> pairs;
  std::vector<Vec3d> params;
  if (error = runPipelineFromCommandLine(*cl, *m.function).error(); error.empty()) {
    params = defaultParamValues(*m.function); // after --bind, which removes some
    error = applyParamOverrides(*m.function, cl->values("--param"), params).error();
  }
  if (error.empty()) {
    Expected<std::string> dirs = readWholeFile(dirsPath.value_or("-"));
    error = dirs ? parseDirectionList(*dirs, dirsPath.value_or("<stdin>"), options, pairs).error() : dirs.error();
  }
  if (!error.empty())
    return fail("brdf-eval", error);
  Interpreter<double> interpreter(*m.function);
  std::optional<SamplingPlan> plan;
  std::optional<Sampler> sampler;
  if (sampleAt || cl->has("--pdf")) {
    plan = planSampling(*m.function);
    sampler.emplace(*m.function, *plan);
  }
  std::string out;
  const bool gradient = cl->has("--gradient") || cl->value("--gradient=");
  if (gradient && (sampleAt || sampler))
    return fail("brdf-eval", "--gradient prints the value's derivatives: not with --sample or --pdf");
  if (gradient || (!m.function->partials.empty() && !sampler)) {
    out += "# r g b";
    for (const Partial &d : m.function->partials)
      out += " " + partialName(*m.function, d);
    out += "\n";
  }
  for (const DirectionPair &p : pairs) {
    if (sampleAt) {
      SampleResult s = sampler->sample(u[0], u[1], p.wo, params);
      out += formatFull(s.wi[0]) + " " + formatFull(s.wi[1]) + " " + formatFull(s.wi[2]) + " " + formatFull(s.pdf) +
             " " + formatFull(s.value[0]) + " " + formatFull(s.value[1]) + " " + formatFull(s.value[2]) + "\n";
    } else if (sampler) {
      out += formatFull(sampler->pdf(p.wi, p.wo, params)) + "\n";
    } else {
      Vec3d rgb = interpreter.evaluate(p.wi, p.wo, params);
      out += formatFull(rgb[0]) + " " + formatFull(rgb[1]) + " " + formatFull(rgb[2]);
      for (const Vec3d &d : interpreter.partials())
        out += "  " + formatFull(d[0]) + " " + formatFull(d[1]) + " " + formatFull(d[2]);
      out += "\n";
    }
  }
  Status written = writeFileAtomically("-", out);
  return written ? 0 : fail("brdf-eval", written.error());
}

int main(int argc, char **argv) { return runTool("brdf-eval", argc, argv, toolMain); }

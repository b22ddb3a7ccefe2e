// brdf-eval: the reference interpreter on the command line. Reads lines of
// six numbers (wi, wo in the local frame; unit vectors) or, with --angles,
// four angles, and prints "r g b" for each, with 17 significant digits. See
// docs/tools/brdf-eval.md.
#include "brdf/Interpreter.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/NumberFormat.h"
#include "brdf/OutputFile.h"
#include "brdf/DirectionList.h"
#include "brdf/ToolSupport.h"
#include <iostream>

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
    "  --param NAME=VALUE    set a parameter (a colour: NAME=r,g,b); repeatable\n";

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  specs.push_back({"--dirs", true});
  specs.push_back({"--normalize", false});
  specs.push_back({"--angles", false});
  specs.push_back({"--param", true, true});
  int status;
  auto cl = parseToolCommandLine("brdf-eval", argc, argv, specs, std::string(kUsage) + pipelineOptionHelp(), status);
  if (!cl)
    return status;
  std::string input, error = singleInput(*cl, input).error();
  DirectionListOptions options;
  options.angles = cl->has("--angles");
  options.normalize = cl->has("--normalize");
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
  std::vector<Vec3d> params = defaultParamValues(*m.function);
  std::vector<DirectionPair> pairs;
  if (error = runPipelineFromCommandLine(*cl, *m.function).error(); error.empty())
    error = applyParamOverrides(*m.function, cl->values("--param"), params).error();
  if (error.empty()) {
    Expected<std::string> dirs = readWholeFile(dirsPath.value_or("-"));
    error = dirs ? parseDirectionList(*dirs, dirsPath.value_or("<stdin>"), options, pairs).error() : dirs.error();
  }
  if (!error.empty())
    return fail("brdf-eval", error);
  Interpreter<double> interpreter(*m.function);
  std::string out;
  for (const DirectionPair &p : pairs) {
    Vec3d rgb = interpreter.evaluate(p.wi, p.wo, params);
    out += formatFull(rgb[0]) + " " + formatFull(rgb[1]) + " " + formatFull(rgb[2]) + "\n";
  }
  Status written = writeFileAtomically("-", out);
  return written ? 0 : fail("brdf-eval", written.error());
}

int main(int argc, char **argv) { return runTool("brdf-eval", argc, argv, toolMain); }

// brdf-plot: the plots BRDF Explorer users look at first, for one or more
// BRDFs overlaid: polar (the plane of incidence), theta_h, and directional
// albedo. SVG or PNG. See docs/tools/brdf-plot.md.
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Plot.h"
#include "brdf/ToolSupport.h"
#include <charconv>
#include <cmath>
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-plot [--kind=polar|theta-h|albedo] [--theta-i=DEG] [--samples=N] [--size=WxH]\n"
    "                 [--param NAME=VALUE]... [--data=FILE.csv] [-O...] INPUT... -o OUT.svg|OUT.png\n"
    "\n"
    "Plots the luminance of each BRDF (f_r; the cosine of an @cosine file divided out):\n"
    "  polar    in the plane of incidence, for the incident angle --theta-i (default 45)\n"
    "  theta-h  against the half-angle, with theta_d = 0 (log scale)\n"
    "  albedo   the directional albedo rho(O) = integral of f_r(I, O) cos theta_I over\n"
    "           I's hemisphere, against theta_o: brdf-check's estimate, on N x N\n"
    "           stratified cosine-weighted samples (--samples, default 64)\n"
    "--param applies to every input that has the parameter. --data writes the curves as CSV.\n";

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *name : {"-o", "--kind", "--theta-i", "--samples", "--size", "--data"})
    specs.push_back({name, true});
  specs.push_back({"--param", true, true});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-plot", error);
  if (handleInfoOptions(cl, "brdf-plot", std::string(kUsage) + pipelineOptionHelp()))
    return 0;
  if (cl.positional().empty())
    return fail("brdf-plot", "no input file (see --help)");
  auto output = cl.value("-o");
  if (!output)
    return fail("brdf-plot", "give the plot's file with -o OUT.svg or -o OUT.png");
  PlotSettings settings;
  std::string kind = cl.value("--kind").value_or("polar");
  if (kind == "theta-h")
    settings.kind = PlotKind::ThetaH;
  else if (kind == "albedo")
    settings.kind = PlotKind::Albedo;
  else if (kind != "polar")
    return fail("brdf-plot", "unknown --kind '" + kind + "'; use polar, theta-h or albedo");
  auto number = [](const std::string &text, double &out) {
    auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
  };
  if (auto t = cl.value("--theta-i"); t && !(number(*t, settings.thetaIncidentDegrees) &&
                                             settings.thetaIncidentDegrees >= 0 && settings.thetaIncidentDegrees < 90))
    return fail("brdf-plot", "--theta-i is an angle in degrees, 0 to 89.99");
  if (auto t = cl.value("--samples")) {
    double n;
    if (!number(*t, n) || n < 2 || n > 4096 || n != std::floor(n))
      return fail("brdf-plot", "--samples is a whole number from 2 to 4096");
    settings.samples = unsigned(n);
  }
  if (auto t = cl.value("--size")) {
    size_t x = t->find('x');
    double w, h;
    if (x == std::string::npos || !number(t->substr(0, x), w) || !number(t->substr(x + 1), h) || w < 200 || h < 150 ||
        w > 8192 || h > 8192)
      return fail("brdf-plot", "--size is WxH, from 200x150 to 8192x8192");
    settings.width = unsigned(w);
    settings.height = unsigned(h);
  }
  std::vector<LoadedModule> modules;
  std::vector<PlotInput> inputs;
  for (const std::string &path : cl.positional()) {
    modules.push_back(loadModule(path, std::cerr));
    if (!modules.back().function)
      return 1;
  }
  for (LoadedModule &m : modules) {
    if (std::string error = runPipelineFromCommandLine(cl, *m.function); !error.empty())
      return fail("brdf-plot", error);
    std::vector<Vec3d> params = defaultParamValues(*m.function);
    std::vector<std::string> mine;
    for (const std::string &a : cl.values("--param"))
      if (m.function->findParam(a.substr(0, a.find('='))) >= 0)
        mine.push_back(a);
    if (std::string error = applyParamOverrides(*m.function, mine, params); !error.empty())
      return fail("brdf-plot", error);
    inputs.push_back({m.function.get(), params, m.function->name});
  }
  std::vector<PlotCurve> curves = samplePlot(inputs, settings);
  if (auto data = cl.value("--data"))
    if (std::string e = writeFileAtomically(*data, plotCsv(curves)); !e.empty())
      return fail("brdf-plot", e);
  if (std::string e = drawPlot(curves, settings, *output); !e.empty())
    return fail("brdf-plot", e);
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-plot", argc, argv, toolMain); }

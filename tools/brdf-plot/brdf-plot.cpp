// brdf-plot: the plots BRDF Explorer users look at first, for one or more
// BRDFs overlaid: polar (the plane of incidence), theta_h, and directional
// albedo; and the image slice (theta_h x theta_d), a panel per BRDF. SVG or
// PNG. See docs/tools/brdf-plot.md.
#include "brdf/MeasuredData.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Plot.h"
#include "brdf/ToolSupport.h"
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-plot [--kind=polar|theta-h|albedo|furnace|sampling|slice|lobe3d] [--theta-i=DEG]\n"
    "                 [--theta-o=DEG] [--phi-d=DEG]\n"
    "                 [--view=AZIMUTH,ELEVATION] [--samples=N] [--size=WxH]\n"
    "                 [--theta-d=DEG] [--measured=TABLE.binary]...\n"
    "                 [--param NAME=VALUE]... [--data=FILE.csv] [-O...] INPUT... -o OUT.svg|OUT.png\n"
    "\n"
    "Plots the luminance of each BRDF (f_r; the cosine of an @cosine file divided out):\n"
    "  polar    in the plane of incidence, for the incident angle --theta-i (default 45)\n"
    "  theta-h  against the half-angle, at theta_d = --theta-d (default 0) and phi_d =\n"
    "           --phi-d (default 90) (log scale)\n"
    "  albedo   the directional albedo rho(O) = integral of f_r(I, O) cos theta_I over\n"
    "           I's hemisphere, against theta_o: brdf-check's estimate, on N x N\n"
    "           stratified cosine-weighted samples (--samples, default 64)\n"
    "  furnace  the white-furnace albedo E(theta_o) at the parameters given and with\n"
    "           every ranged parameter at 1/4 and 3/4 of its range, estimated with the\n"
    "           BRDF's importance sampler on N x N stratified samples (brdf-check\n"
    "           --furnace's table; docs/sampling.md)\n"
    "  sampling for O at --theta-o (default 45), the density over theta_i of the\n"
    "           directions the BRDF's sampler draws (50 N^2 of them, a histogram of\n"
    "           one-degree bins) against its pdf's marginal\n"
    "  slice    over theta_h (across) x theta_d (up), one-degree cells, at phi_d\n"
    "           (--phi-d, default 90): log scale, a colour bar, a panel per BRDF;\n"
    "           grey where I or O is below the horizon\n"
    "  lobe3d   f_r cos theta_i for the incident angle --theta-i (default 45) as a\n"
    "           surface over the outgoing hemisphere, seen from --view (default\n"
    "           -60,25: azimuth and elevation in degrees), a panel per BRDF\n"
    "--param applies to every input that has the parameter. --data writes the curves as CSV.\n"
    "--measured overlays a MERL table (nearest cell; docs/fitting.md) on a polar, theta-h or\n"
    "slice plot; repeatable.\n";

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *name :
       {"-o", "--kind", "--theta-i", "--theta-o", "--theta-d", "--phi-d", "--view", "--samples", "--size", "--data"})
    specs.push_back({name, true});
  specs.push_back({"--measured", true, true});
  specs.push_back({"--param", true, true});
  int status;
  auto cl = parseToolCommandLine("brdf-plot", argc, argv, specs, std::string(kUsage) + pipelineOptionHelp(), status);
  if (!cl)
    return status;
  auto output = cl->value("-o");
  PlotSettings settings;
  std::string error = cl->positional().empty() && cl->values("--measured").empty() ? "no input file (see --help)"
                      : !output                ? "give the plot's file with -o OUT.svg or -o OUT.png"
                                               : plotSettingsFromCommandLine(*cl, settings).error();
  if (!error.empty())
    return fail("brdf-plot", error);
  std::vector<LoadedModule> modules;
  for (const std::string &path : cl->positional()) {
    modules.push_back(loadModule(path, std::cerr));
    if (!modules.back().function)
      return 1;
  }
  std::vector<PlotInput> inputs;
  for (LoadedModule &m : modules) {
    if (error = runPipelineFromCommandLine(*cl, *m.function, 2).error(); !error.empty())
      return fail("brdf-plot", error);
    // --param applies to the inputs that have the parameter.
    std::vector<Vec3d> params = defaultParamValues(*m.function);
    std::vector<std::string> mine;
    for (const std::string &a : cl->values("--param"))
      if (m.function->findParam(a.substr(0, a.find('='))) >= 0)
        mine.push_back(a);
    if (error = applyParamOverrides(*m.function, mine, params).error(); !error.empty())
      return fail("brdf-plot", error);
    inputs.push_back({m.function.get(), params, m.function->name});
  }
  std::vector<MerlTable> tables;
  tables.reserve(cl->values("--measured").size());
  for (const std::string &path : cl->values("--measured")) {
    Expected<MerlTable> table = MerlTable::read(path);
    if (!table)
      return fail("brdf-plot", table.error());
    tables.push_back(std::move(*table));
  }
  for (size_t k = 0; k < tables.size(); ++k) {
    const MerlTable &table = tables[k];
    std::string path = cl->values("--measured")[k];
    inputs.push_back({nullptr, {}, path.substr(path.find_last_of('/') + 1),
                      [&table](const Vec3d &wi, const Vec3d &wo) { return table.lookup(wi, wo); }});
  }
  error = plotToFile(inputs, settings, *output, cl->value("--data").value_or("")).error();
  return error.empty() ? 0 : fail("brdf-plot", error);
}

int main(int argc, char **argv) { return runTool("brdf-plot", argc, argv, toolMain); }

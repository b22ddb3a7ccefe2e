#include "brdf/ToolSupport.h"
#include "brdf/PassManager.h"
#include <charconv>
#include <cmath>
#include <iostream>

namespace brdf {

std::vector<OptionSpec> pipelineOptionSpecs() {
  return {{"-O", true, false, true},
          {"-passes", true},
          {"--passes", true},
          {"--print-after-all", false},
          {"--verify-each", false},
          {"--stats", false},
          {"--time-passes", false},
          {"--fast-math", false},
          {"--fresnel", true}};
}

const char *pipelineOptionHelp() {
  return "  -O0 -O1 -O2 -O3       optimisation level (default -O0: the IR as written)\n"
         "  -passes=a,b,c         run these passes in order (after -O's pipeline)\n"
         "  --print-after-all     print the IR to stderr after every pass\n"
         "  --verify-each         verify the IR after every pass\n"
         "  --stats               print each pass's instruction counts before and after\n"
         "  --time-passes         print the time spent in each pass\n"
         "  --fresnel=KIND        how fresnel-inline expands fresnel(): schlick (default),\n"
         "                        exact (dielectric) or sg (spherical-Gaussian fit)\n"
         "  --fast-math           allow rewrites that are not exact in IEEE arithmetic\n";
}

std::string runPipelineFromCommandLine(const CommandLine &cl, Function &f) {
  PassManager pm;
  PassOptions passOptions;
  passOptions.fastMath = cl.has("--fast-math");
  std::string fresnel = cl.value("--fresnel").value_or("schlick");
  if (fresnel == "exact")
    passOptions.fresnel = FresnelExpansion::Exact;
  else if (fresnel == "sg")
    passOptions.fresnel = FresnelExpansion::SphericalGaussian;
  else if (fresnel != "schlick")
    return "unknown --fresnel kind '" + fresnel + "'; use schlick, exact or sg";
  pm.setPassOptions(passOptions);
  if (auto level = cl.value("-O")) {
    if (level->size() != 1 || (*level)[0] < '0' || (*level)[0] > '3')
      return "unknown optimisation level '-O" + *level + "'; use -O0, -O1, -O2 or -O3";
    pm.addOptimizationLevel(unsigned((*level)[0] - '0'));
  }
  for (const char *name : {"-passes", "--passes"})
    for (const std::string &pipeline : cl.values(name))
      if (std::string error = pm.addPipeline(pipeline); !error.empty())
        return error;
  PassRunOptions options;
  options.printAfterAll = cl.has("--print-after-all");
  options.verifyEach = cl.has("--verify-each");
  options.stats = cl.has("--stats");
  options.timePasses = cl.has("--time-passes");
  options.log = &std::cerr;
  std::vector<std::string> failures = pm.run(f, options);
  if (!failures.empty())
    return "the IR is invalid " + failures.front();
  return "";
}

static bool parseDouble(std::string_view text, double &out) {
  auto result = std::from_chars(text.data(), text.data() + text.size(), out);
  return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::string applyParamOverrides(const Function &f, const std::vector<std::string> &assignments,
                                std::vector<Vec3d> &values) {
  for (const std::string &a : assignments) {
    size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      return "--param expects NAME=VALUE (or NAME=r,g,b for a colour), got '" + a + "'";
    std::string name = a.substr(0, eq);
    int index = f.findParam(name);
    if (index < 0) {
      std::string known;
      for (const Parameter &p : f.params)
        known += (known.empty() ? "" : ", ") + p.name;
      return "unknown parameter '" + name + "'" +
             (known.empty() ? " (this BRDF has no parameters)" : "; the parameters are: " + known);
    }
    const Parameter &p = f.params[size_t(index)];
    std::string_view rest = std::string_view(a).substr(eq + 1);
    std::vector<double> numbers;
    while (true) {
      size_t comma = rest.find(',');
      double v;
      std::string_view piece = rest.substr(0, comma);
      if (piece == "true")
        v = 1;
      else if (piece == "false")
        v = 0;
      else if (!parseDouble(piece, v))
        return "the value of parameter '" + name + "' is not a number: '" + std::string(piece) + "'";
      numbers.push_back(v);
      if (comma == std::string_view::npos)
        break;
      rest = rest.substr(comma + 1);
    }
    if (p.kind == ParamKind::Color && numbers.size() == 1)
      numbers = {numbers[0], numbers[0], numbers[0]};
    if (p.kind == ParamKind::Color ? numbers.size() != 3 : numbers.size() != 1)
      return "parameter '" + name + "' is a " + (p.kind == ParamKind::Color ? "colour: give r,g,b" : "float: give one number");
    values[size_t(index)] = {numbers[0], numbers[numbers.size() > 1 ? 1 : 0], numbers[numbers.size() > 2 ? 2 : 0]};
  }
  return "";
}

void addInfoOptionSpecs(std::vector<OptionSpec> &specs) {
  for (const char *name : {"--help", "-h", "--version"})
    specs.push_back({name, false});
}

bool handleInfoOptions(const CommandLine &cl, const char *tool, const std::string &help) {
  if (cl.has("--help") || cl.has("-h")) {
    std::cout << help << "  --help, --version\n";
    return true;
  }
  if (cl.has("--version")) {
    std::cout << tool << " " << kVersion << "\n";
    return true;
  }
  return false;
}

int fail(const char *tool, const std::string &message) {
  std::cerr << tool << ": error: " << message << "\n";
  return 1;
}

} // namespace brdf

#include "brdf/ToolSupport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/LargeInputHeap.h"
#include "brdf/IRVerifier.h"
#include "brdf/OutputFile.h"
#include "brdf/PassManager.h"
#include "brdf/Pipeline.h"
#include "brdf/Specialization.h"
#include "brdf/LobeAnalysis.h"
#include "brdf/EnergyCompensation.h"
#include <charconv>
#include <cstdlib>
#include <cmath>
#include <exception>
#include <iostream>
#include <new>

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
          {"--fresnel", true},
          {"--assume-finite", false},
          {"--no-guard", false},
          {"--remarks", false},
          {"--remarks=", true, true, true},
          {"--precision", true},
          {"--max-rel-error", true},
          {"--bind", true, true},
          {"--prune-interface", false},
          {"--assume-hemisphere", false},
          {"--energy-compensation", false},
          {"--gradient", false},
          {"--gradient=", true, false, true},
          {"--precise-math", false},
          {"--disable-verify", false}};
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
         "  --fast-math           allow rewrites that are not exact in IEEE arithmetic\n"
         "  --assume-finite       treat every value as finite: x*0 -> 0 removes a switched-off lobe\n"
         "  --no-guard            leave guard out of -O2/-O3: NaN and Inf stay where the\n"
         "                        formula has them (docs/numerics.md)\n"
         "  --precision=P         what the guards are sized for: float (default), gpu (float;\n"
         "                        brdf-check also models the GPU builtins' allowed error) or fp16\n"
         "                        (GLSL ES mediump; also rewrites 1 - dot(u,v)^2 as |u x v|^2)\n"
         "  --max-rel-error=E     at -O2/-O3, let approx replace pow/exp/exp2 by polynomials\n"
         "                        while the predicted relative error stays under E\n"
         "  --remarks             print what passes changed and why (every guard), with its line\n"
         "  --remarks=KIND        only these remarks: passes (as --remarks) or sampling (the\n"
         "                        lobes the sampler recognised, and why a summand fell back)\n"
         "  --bind NAME=VALUE     make a parameter a constant (specialisation; implies\n"
         "                        --assume-finite and --prune-interface); repeatable\n"
         "  --precise-math        after the passes, replace acos, asin, atan, atan2 by the\n"
         "                        project's expansions (within 2e-8): GPUs may be 4096 ulp off\n"
         "  --energy-compensation add the multiple scattering a microfacet lobe loses (Kulla-Conty;\n"
         "                        its albedo tabulated from the formula: docs/sampling.md)\n"
         "  --gradient[=a,b]      add the derivatives of the result with respect to these\n"
         "                        parameters (default: every float and colour parameter)\n"
         "                        before the passes run: docs/derivatives.md\n"
         "  --assume-hemisphere   the BRDF is 0 wherever N.I <= 0 or N.O <= 0, as @hemisphere\n"
         "                        makes it: the passes then take both cosines positive\n"
         "  --prune-interface     after the pipeline, drop the parameters (and the tangent\n"
         "                        frame) the program no longer reads: changes the interface\n"
         "  --disable-verify      do not verify the IR the pipeline produced (it is verified\n"
         "                        by default)\n";
}

Status passOptionsFromCommandLine(const CommandLine &cl, PassOptions &passOptions) {
  passOptions.fastMath = cl.has("--fast-math");
  passOptions.assumeFinite = cl.has("--assume-finite");
  passOptions.guard = !cl.has("--no-guard");
  std::string precision = cl.value("--precision").value_or("float");
  if (precision == "fp16")
    passOptions.precision = PassOptions::Precision::Half;
  else if (precision != "float" && precision != "gpu") // gpu: float, as GPUs compute it
    return failure("unknown --precision '" + precision + "'; use float, gpu or fp16");
  if (auto e = cl.value("--max-rel-error")) {
    char *end = nullptr;
    double value = std::strtod(e->c_str(), &end);
    if (e->empty() || *end != 0 || !(value > 0 && value < 1))
      return failure("--max-rel-error wants a number between 0 and 1, such as 1e-3, not '" + *e + "'");
    passOptions.maxRelativeError = value;
  }
  std::string fresnel = cl.value("--fresnel").value_or("schlick");
  if (fresnel == "exact")
    passOptions.fresnel = FresnelExpansion::Exact;
  else if (fresnel == "sg")
    passOptions.fresnel = FresnelExpansion::SphericalGaussian;
  else if (fresnel != "schlick")
    return failure("unknown --fresnel kind '" + fresnel + "'; use schlick, exact or sg");
  return {};
}

Status optimizationLevelFromCommandLine(const CommandLine &cl, std::optional<unsigned> &level) {
  if (auto text = cl.value("-O")) {
    if (text->size() != 1 || (*text)[0] < '0' || (*text)[0] > '3')
      return failure("unknown optimisation level '-O" + *text + "'; use -O0, -O1, -O2 or -O3");
    level = unsigned((*text)[0] - '0');
  }
  return {};
}

Status pipelineFromCommandLine(const CommandLine &cl, Pipeline &pipeline) {
  if (Status status = passOptionsFromCommandLine(cl, pipeline.passOptions); !status)
    return status;
  if (Status status = optimizationLevelFromCommandLine(cl, pipeline.level); !status)
    return status;
  for (const char *name : {"-passes", "--passes"})
    for (const std::string &passes : cl.values(name))
      pipeline.passes.push_back(passes);
  pipeline.bindings = cl.values("--bind");
  pipeline.pruneInterface = cl.has("--prune-interface");
  pipeline.assumeHemisphere = cl.has("--assume-hemisphere");
  pipeline.energyCompensation = cl.has("--energy-compensation");
  if (auto names = cl.value("--gradient=")) {
    Expected<std::vector<std::string>> split = parameterNameList("--gradient=", *names);
    if (!split)
      return failure(split.error());
    pipeline.gradient = *split;
  } else if (cl.has("--gradient")) {
    pipeline.gradient.emplace();
  }
  pipeline.preciseMath = cl.has("--precise-math");
  pipeline.verify = !cl.has("--disable-verify");
  PassRunOptions &options = pipeline.runOptions;
  options.printAfterAll = cl.has("--print-after-all");
  options.verifyEach = cl.has("--verify-each");
  options.stats = cl.has("--stats");
  options.timePasses = cl.has("--time-passes");
  options.log = &std::cerr;
  return {};
}

Expected<std::vector<std::string>> parameterNameList(const std::string &option, const std::string &text) {
  std::vector<std::string> names;
  for (size_t start = 0; start <= text.size();) {
    size_t comma = std::min(text.find(',', start), text.size());
    if (comma == start)
      return failure(option + " takes parameter names separated by commas, not '" + text + "'");
    names.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return names;
}

Status runPipelineFromCommandLine(const CommandLine &cl, Function &f, std::optional<unsigned> defaultLevel,
                                  bool gradientByDefault) {
  Pipeline pipeline;
  if (Status status = pipelineFromCommandLine(cl, pipeline); !status)
    return status;
  if (gradientByDefault && !pipeline.gradient)
    pipeline.gradient.emplace();
  if (!pipeline.level && pipeline.passes.empty())
    pipeline.level = defaultLevel;
  bool passRemarks = cl.has("--remarks"), samplingRemarks = false;
  for (const std::string &kind : cl.values("--remarks=")) {
    if (kind == "passes")
      passRemarks = true;
    else if (kind == "sampling")
      samplingRemarks = true;
    else
      return failure("unknown remark kind '" + kind + "'; the kinds are passes and sampling");
  }
  std::vector<Remark> remarks;
  if (passRemarks)
    pipeline.passOptions.remarks = &remarks;
  Status ran = runPipeline(f, pipeline);
  if (ran && samplingRemarks) {
    SamplingPlan plan = planSampling(f);
    remarks.insert(remarks.end(), plan.remarks.begin(), plan.remarks.end());
    remarks.push_back({"sampling", f.resultLoc, "strategy " + plan.strategy()});
  }
  for (const Remark &remark : remarks)
    std::cerr << formatRemark(f.sourceFile.empty() ? f.name : f.sourceFile, remark) << "\n";
  return ran;
}

Status applyChosenMeaning(const CommandLine &cl, Function &f) {
  PassOptions passOptions;
  if (Status status = passOptionsFromCommandLine(cl, passOptions); !status)
    return status;
  if (Status status = applyBindings(cl.values("--bind"), f); !status)
    return status;
  if (cl.has("--energy-compensation"))
    if (Status compensated = compensateEnergy(f); !compensated)
      return compensated;
  if (cl.has("--assume-hemisphere"))
    maskToHemisphere(f);
  if (passOptions.fresnel == FresnelExpansion::Schlick)
    return {}; // the language's own fresnel()
  PassManager pm;
  pm.setPassOptions(passOptions);
  if (Status status = pm.addPipeline("fresnel-inline"); !status)
    return status;
  std::vector<std::string> failures = pm.run(f, PassRunOptions{});
  if (!failures.empty())
    return failure("the IR is invalid " + failures.front());
  return {};
}

Status applyParamOverrides(const Function &f, const std::vector<std::string> &assignments,
                                std::vector<Vec3d> &values) {
  for (const std::string &a : assignments) {
    ParameterBinding binding;
    if (Status parsed = parseParameterAssignment(f, a, binding); !parsed)
      return failure("--param: " + parsed.error());
    values[binding.index] = binding.value;
  }
  return {};
}

void addInfoOptionSpecs(std::vector<OptionSpec> &specs) {
  for (const char *name : {"--help", "-h", "--version"})
    specs.push_back({name, false});
  specs.push_back({"-W", true, true, true});
}

Status applyWarningOptions(const CommandLine &cl) {
  WarningPolicy policy;
  if (Status s = policy.applyAll(cl.values("-W")); !s)
    return s;
  setToolWarningPolicy(policy);
  return {};
}

bool handleInfoOptions(const CommandLine &cl, const char *tool, const std::string &help) {
  if (cl.has("--help") || cl.has("-h")) {
    std::cout << help << "  --help, --version\n" << warningOptionHelp();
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

int runTool(const char *tool, int argc, char **argv, int (*body)(int, char **)) {
  prepareHeapForLargeInputs();
  try {
    return body(argc, argv);
  } catch (const std::bad_alloc &) {
    return fail(tool, "out of memory");
  } catch (const std::exception &e) {
    return fail(tool, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(tool, "internal error: an unknown exception");
  }
}

Status refuseOutputOverInput(const std::string &output, const std::string &input) {
  if (isSameRegularFile(output, input))
    return failure("the output file '" + output + "' is the input file: it would be overwritten");
  return {};
}

std::optional<CommandLine> parseToolCommandLine(const char *tool, int argc, char **argv, std::vector<OptionSpec> specs,
                                                const std::string &help, int &status) {
  addInfoOptionSpecs(specs);
  CommandLine cl(std::move(specs));
  status = 0;
  if (Status parsed = cl.parse(argc, argv); !parsed) {
    status = fail(tool, parsed.error());
    return std::nullopt;
  }
  if (handleInfoOptions(cl, tool, help))
    return std::nullopt;
  if (Status warnings = applyWarningOptions(cl); !warnings) {
    status = fail(tool, warnings.error());
    return std::nullopt;
  }
  return cl;
}

Status singleInput(const CommandLine &cl, std::string &input) {
  if (cl.positional().size() != 1)
    return failure(cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  input = cl.positional()[0];
  return {};
}

std::function<void(double, const char *)> progressBar(const char *tool) {
  return [tool](double done, const char *stage) {
    int width = 30, filled = int(done * width);
    std::cerr << "\r" << tool << ": [" << std::string(size_t(filled), '=') << std::string(size_t(width - filled), ' ')
              << "] " << int(done * 100) << "% " << stage << "   " << (done >= 1 ? "\n" : "") << std::flush;
  };
}

} // namespace brdf

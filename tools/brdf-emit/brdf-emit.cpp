// brdf-emit: reads a BRDF (.brdf or .bir) and writes code for one target.
// The `llc` of this compiler; see docs/tools/brdf-emit.md.
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Scene.h"
#include "brdf/Target.h"
#include "brdf/TargetOutputs.h"
#include "brdf/ToolSupport.h"
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-emit [--target=NAME] [--stage=fragment|vertex] [--emit=shader|function|reflection|material|gradient]\n"
    "                 [--profile=P] [--runtime=inline|include] [--prefix=NAME] [--params=uniforms|struct|ubo]\n"
    "                 [-O...] [-passes=LIST]\n"
    "                 [-o FILE] INPUT\n"
    "\n"
    "Reads a BRDF source (.brdf) or textual IR (.bir); INPUT '-' is standard input.\n"
    "\n"
    "options:\n"
    "  --target=NAME         the backend (default glsl); --list-targets names them all\n"
    "  --stage=STAGE         fragment (default) or vertex: which shader of the pair\n"
    "  --emit=KIND           shader (default): a complete shader; function: the BRDF\n"
    "                        function and its parameter declarations; reflection: JSON\n"
    "                        of the name, parameters and builtins; material: an engine's\n"
    "                        material file with the shader and the defaults (Godot's .tres);\n"
    "                        gradient (C++, GLSL, HLSL): the value and its derivatives,\n"
    "                        C++'s eval_grad or the function with out vec3 grad[K]\n"
    "                        (implies --gradient: docs/derivatives.md)\n"
    "  --profile=P           a target's dialect (GLSL: 330, the default, 450 or es300)\n"
    "  --runtime=WHERE       C++: inline (default): the runtime copied in, a self-contained\n"
    "                        header; include: #include <brdfc/runtime/cpp.h>, installed\n"
    "                        with brdfc, one copy of the runtime for many BRDFs\n"
    "  --prefix=NAME         start every global name (function, helpers, uniforms,\n"
    "                        constant buffer) with NAME, so several BRDFs share a shader\n"
    "  --params=MODE         uniforms (default): parameters are globals; struct: one\n"
    "                        struct argument, for engines that own their uniform layout;\n"
    "                        ubo (GLSL): one std140 uniform block, offsets in the reflection\n"
    "  -o FILE               write to FILE (default: standard output); written only\n"
    "                        when the whole run succeeds\n"
    "  --scene=FILE --out-dir=DIR [--report]\n"
    "                        specialise every material of a scene file for its targets\n"
    "                        (docs/scenes.md); --report prints instructions, uniforms,\n"
    "                        varyings and builtins before and after\n";

// --scene: every material the scene uses, specialised, for every target.
static int emitScene(const CommandLine &cl, const std::string &scene) {
  auto outDir = cl.value("--out-dir");
  if (!outDir)
    return fail("brdf-emit", "--scene needs --out-dir=DIR");
  if (!cl.positional().empty())
    return fail("brdf-emit", "--scene takes no input file: the scene names the .brdf files");
  SceneBuildOptions options;
  options.report = cl.has("--report");
  std::optional<unsigned> level;
  if (Status status = optimizationLevelFromCommandLine(cl, level); !status)
    return fail("brdf-emit", status.error());
  options.optimizationLevel = level.value_or(options.optimizationLevel);
  SceneBuildResult result;
  size_t written = writeScene(scene, *outDir, options, std::cerr, result);
  for (const std::string &e : result.errors)
    std::cerr << (e.find(": error: ") == std::string::npos ? "brdf-emit: error: " : "") << e << "\n";
  if (!written)
    return 1;
  std::cout << result.report;
  std::cerr << "brdf-emit: wrote " << written << " files to " << *outDir << " (manifest.json lists them)\n";
  return 0;
}

// --profile, or C++'s --runtime (its profile: "" copies the runtime in,
// "include" includes the installed runtime header).
static Expected<std::string> profileOption(const CommandLine &cl, const std::string &target) {
  std::string profile = cl.value("--profile").value_or("");
  auto runtime = cl.value("--runtime");
  if (!runtime)
    return profile;
  if (target != "cpp")
    return failure("--runtime is the C++ target's option; --target=" + target + " has none");
  if (*runtime != "include" && *runtime != "inline")
    return failure("unknown --runtime '" + *runtime + "'; use inline (the default) or include");
  if (cl.has("--profile"))
    return failure("--runtime and --profile both choose the C++ target's profile; give one");
  return std::string(*runtime == "include" ? "include" : "");
}

// --list-outputs: the files the target writes for one BRDF, a line each:
// the suffix, a tab, and the options that emit it (brdf_add_shaders reads this).
static int listOutputs(const std::string &target, const std::string &profile) {
  std::vector<TargetOutput> outputs = targetOutputs(target, profile);
  if (outputs.empty())
    return fail("brdf-emit", "unknown target '" + target + "'; the targets are: " + knownTargetList());
  for (const TargetOutput &o : outputs)
    std::cout << o.suffix << "\t--emit=" << emitKindName(o.options.emit)
              << " --stage=" << (o.options.stage == ShaderStage::Vertex ? "vertex" : "fragment")
              << (profile.empty() ? "" : " --profile=" + profile) << "\n";
  return 0;
}

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *name :
       {"-o", "--target", "--stage", "--emit", "--profile", "--runtime", "--prefix", "--params", "--scene", "--out-dir"})
    specs.push_back({name, true});
  specs.push_back({"--list-targets", false});
  specs.push_back({"--list-outputs", false});
  specs.push_back({"--report", false});
  int status;
  auto cl = parseToolCommandLine("brdf-emit", argc, argv, specs,
                                 std::string(kUsage) + pipelineOptionHelp() + "  --list-targets        list the targets\n" +
                                     "  --list-outputs        list the files --target writes per BRDF, with their options\n",
                                 status);
  if (!cl)
    return status;
  if (cl->has("--list-targets")) {
    for (const TargetInfo &t : registeredTargets())
      std::cout << t.name << "\t" << t.description << "\n";
    return 0;
  }
  if (cl->has("--list-outputs")) {
    std::string listed = cl->value("--target").value_or("glsl");
    Expected<std::string> profile = profileOption(*cl, listed);
    return profile ? listOutputs(listed, *profile) : fail("brdf-emit", profile.error());
  }
  if (auto scene = cl->value("--scene"))
    return emitScene(*cl, *scene);
  std::string targetName = cl->value("--target").value_or("glsl"), input, error;
  auto target = createTarget(targetName);
  if (!target)
    return fail("brdf-emit", "unknown target '" + targetName + "'; the targets are: " + knownTargetList());
  TargetOptions options;
  Expected<std::string> profile = profileOption(*cl, targetName);
  if (!profile)
    return fail("brdf-emit", profile.error());
  error = targetOptionsNamed(cl->value("--emit").value_or("shader"), cl->value("--stage").value_or("fragment"),
                             *profile, cl->value("--prefix").value_or(""), cl->value("--params").value_or("uniforms"),
                             options)
              .error();
  if (error.empty())
    error = singleInput(*cl, input).error();
  std::string output = cl->value("-o").value_or("-");
  if (error.empty())
    error = refuseOutputOverInput(output, input).error();
  if (!error.empty())
    return fail("brdf-emit", error);
  LoadedModule m = loadModule(input, std::cerr);
  if (!m.function)
    return 1;
  const bool gradient = options.emit == EmitKind::Gradient && target->supports(EmitKind::Gradient);
  if (error = runPipelineFromCommandLine(*cl, *m.function, std::nullopt, gradient).error(); !error.empty())
    return fail("brdf-emit", error);
  Expected<std::string> text = target->emit(*m.function, options);
  Status written = text ? writeFileAtomically(output, *text) : forward(text);
  return written ? 0 : fail("brdf-emit", written.error());
}

int main(int argc, char **argv) { return runTool("brdf-emit", argc, argv, toolMain); }

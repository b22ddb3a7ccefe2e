// brdf-emit: reads a BRDF (.brdf or .bir) and writes code for one target.
// The `llc` of this compiler; see docs/tools/brdf-emit.md.
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/Scene.h"
#include "brdf/Target.h"
#include "brdf/ToolSupport.h"
#include <algorithm>
#include <cctype>
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-emit [--target=NAME] [--stage=fragment|vertex] [--emit=shader|function|reflection]\n"
    "                 [--profile=P] [--prefix=NAME] [--params=uniforms|struct|ubo] [-O...] [-passes=LIST]\n"
    "                 [-o FILE] INPUT\n"
    "\n"
    "Reads a BRDF source (.brdf) or textual IR (.bir); INPUT '-' is standard input.\n"
    "\n"
    "options:\n"
    "  --target=NAME         the backend (default glsl); --list-targets names them all\n"
    "  --stage=STAGE         fragment (default) or vertex: which shader of the pair\n"
    "  --emit=KIND           shader (default): a complete shader; function: the BRDF\n"
    "                        function and its parameter declarations; reflection: JSON\n"
    "                        of the name, parameters and builtins\n"
    "  --profile=P           a target's dialect (GLSL: 330, the default, 450 or es300)\n"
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
  if (auto level = cl.value("-O")) {
    if (level->size() != 1 || (*level)[0] < '0' || (*level)[0] > '3')
      return fail("brdf-emit", "unknown optimisation level '-O" + *level + "'");
    options.optimizationLevel = unsigned((*level)[0] - '0');
  }
  SceneBuildResult result = buildScene(scene, options, std::cerr);
  if (!result.errors.empty()) {
    for (const std::string &e : result.errors)
      std::cerr << (e.find(": error: ") == std::string::npos ? "brdf-emit: error: " : "") << e << "\n";
    return 1;
  }
  // Everything was generated before the first file is written, and the
  // files land all at once, the manifest last.
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto &[name, text] : result.files)
    if (name != "manifest.json")
      files.emplace_back(name, text);
  files.emplace_back("manifest.json", result.files.at("manifest.json"));
  if (std::string e = writeFilesAtomically(*outDir, files); !e.empty())
    return fail("brdf-emit", e);
  if (options.report)
    std::cout << result.report;
  std::cerr << "brdf-emit: wrote " << result.files.size() << " files to " << *outDir << " (manifest.json lists them)\n";
  return 0;
}

static bool isIdentifierPrefix(const std::string &s) {
  if (std::isdigit((unsigned char)s[0]))
    return false;
  return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum((unsigned char)c) || c == '_'; });
}

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  for (const char *name : {"-o", "--target", "--stage", "--emit", "--profile", "--prefix", "--params", "--scene", "--out-dir"})
    specs.push_back({name, true});
  specs.push_back({"--list-targets", false});
  specs.push_back({"--report", false});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (std::string error = cl.parse(argc, argv); !error.empty())
    return fail("brdf-emit", error);
  if (handleInfoOptions(cl, "brdf-emit",
                        std::string(kUsage) + pipelineOptionHelp() + "  --list-targets        list the targets\n"))
    return 0;
  if (cl.has("--list-targets")) {
    for (const TargetInfo &t : registeredTargets())
      std::cout << t.name << "\t" << t.description << "\n";
    return 0;
  }
  if (auto scene = cl.value("--scene"))
    return emitScene(cl, *scene);
  std::string targetName = cl.value("--target").value_or("glsl");
  auto target = createTarget(targetName);
  if (!target)
    return fail("brdf-emit", "unknown target '" + targetName + "'; the targets are: " + knownTargetList());
  TargetOptions options;
  std::string stage = cl.value("--stage").value_or("fragment");
  if (stage == "vertex")
    options.stage = ShaderStage::Vertex;
  else if (stage != "fragment")
    return fail("brdf-emit", "unknown stage '" + stage + "'; use fragment or vertex");
  std::string emit = cl.value("--emit").value_or("shader");
  if (emit == "function")
    options.emit = EmitKind::Function;
  else if (emit == "reflection")
    options.emit = EmitKind::Reflection;
  else if (emit != "shader")
    return fail("brdf-emit", "unknown --emit kind '" + emit + "'; use shader, function or reflection");
  options.profile = cl.value("--profile").value_or("");
  options.prefix = cl.value("--prefix").value_or("");
  if (!options.prefix.empty() && !isIdentifierPrefix(options.prefix))
    return fail("brdf-emit", "--prefix '" + options.prefix + "' cannot start an identifier: use letters, digits and "
                                                             "'_', not starting with a digit (such as --prefix=ggx_)");
  std::string parameters = cl.value("--params").value_or("uniforms");
  if (auto passing = parameterPassingNamed(parameters))
    options.parameters = *passing;
  else
    return fail("brdf-emit", "unknown --params '" + parameters + "'; use uniforms, struct or ubo");
  if (cl.positional().size() != 1)
    return fail("brdf-emit", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  if (std::string error = refuseOutputOverInput(cl.value("-o").value_or("-"), cl.positional()[0]); !error.empty())
    return fail("brdf-emit", error);

  LoadedModule m = loadModule(cl.positional()[0], std::cerr);
  if (!m.function)
    return 1;
  if (std::string error = runPipelineFromCommandLine(cl, *m.function); !error.empty())
    return fail("brdf-emit", error);
  std::string error;
  std::string text = target->emit(*m.function, options, error);
  if (!error.empty())
    return fail("brdf-emit", error);
  if (std::string e = writeFileAtomically(cl.value("-o").value_or("-"), text); !e.empty())
    return fail("brdf-emit", e);
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-emit", argc, argv, toolMain); }

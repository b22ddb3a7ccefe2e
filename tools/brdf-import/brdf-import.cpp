// brdf-import: a Disney BRDF Explorer .brdf file (an `analytic` header, a
// parameters block, GLSL) translated into this project's language, or into
// textual IR. See docs/tools/brdf-import.md.
#include "brdf/BrdfExplorerImport.h"
#include "brdf/IRPrinter.h"
#include "brdf/ModuleLoader.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-import [--ir] [-o FILE] INPUT\n"
    "\n"
    "Reads a BRDF Explorer analytic .brdf file (INPUT '-' is standard input): its\n"
    "parameters and its GLSL function vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y),\n"
    "which glslang parses. Writes the BRDF in this project's language, where L, V, N,\n"
    "X, Y are I, O, N, T, B; what cannot be translated is an error at its GLSL line.\n"
    "\n"
    "options:\n"
    "  -o FILE               write to FILE (default: standard output); written only\n"
    "                        when the whole run succeeds\n"
    "  --ir                  write the textual IR (.bir) instead of the language\n";

static int toolMain(int argc, char **argv) {
  std::vector<OptionSpec> specs = {{"-o", true}, {"--ir", false}};
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (Status status = cl.parse(argc, argv); !status)
    return fail("brdf-import", status.error());
  if (handleInfoOptions(cl, "brdf-import", kUsage))
    return 0;
  if (Status status = applyWarningOptions(cl); !status)
    return fail("brdf-import", status.error());
  if (cl.positional().size() != 1)
    return fail("brdf-import", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  const std::string &input = cl.positional()[0];
  std::string output = cl.value("-o").value_or("-");
  if (Status status = refuseOutputOverInput(output, input); !status)
    return fail("brdf-import", status.error());
  Expected<std::string> text = readWholeFile(input);
  if (!text)
    return fail("brdf-import", text.error());
  SourceBuffer file(input == "-" ? "<stdin>" : input, std::move(*text));
  DiagnosticEngine diags(&file);
  diags.setWarningPolicy(toolWarningPolicy());
  FrontendOptions options;
  options.defaultName = fileStem(input);
  BrdfExplorerTranslation translation;
  std::unique_ptr<Function> function = importBrdfExplorer(file, diags, options, &translation);
  std::cerr << formatDiagnosticReport(diags.diagnostics(), &file);
  if (!function)
    return 1;
  if (Status written = writeFileAtomically(output, cl.has("--ir") ? printFunction(*function) : translation.source);
      !written)
    return fail("brdf-import", written.error());
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-import", argc, argv, toolMain); }

// brdf-opt: reads a BRDF (.brdf or .bir), runs passes, writes textual IR.
// The `opt` of this compiler; see docs/tools/brdf-opt.md.
#include "brdf/IRPrinter.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/ModuleLoader.h"
#include "brdf/Pass.h"
#include "brdf/OutputFile.h"
#include "brdf/ToolSupport.h"
#include <iostream>

using namespace brdf;

static const char *kUsage =
    "usage: brdf-opt [-O0|-O1|-O2|-O3] [-passes=LIST] [--print-after-all] [--verify-each] [-o FILE] INPUT\n"
    "\n"
    "Reads a BRDF source (.brdf) or textual IR (.bir); INPUT '-' is standard input, and\n"
    "the format is recognised from the content. Runs the passes and writes textual IR.\n"
    "\n"
    "options:\n"
    "  -o FILE               write the IR to FILE (default: standard output); written\n"
    "                        only when the whole run succeeds\n";

static int toolMain(int argc, char **argv) {
  enableBrdfExplorerImport(); // reads BRDF Explorer files too (docs/tools/brdf-import.md)
  std::vector<OptionSpec> specs = pipelineOptionSpecs();
  specs.push_back({"-o", true});
  specs.push_back({"--list-passes", false});
  addInfoOptionSpecs(specs);
  CommandLine cl(specs);
  if (Status status = cl.parse(argc, argv); !status)
    return fail("brdf-opt", status.error());
  if (handleInfoOptions(cl, "brdf-opt",
                        std::string(kUsage) + pipelineOptionHelp() +
                            "  --list-passes         list the passes and what each does\n"))
    return 0;
  if (Status status = applyWarningOptions(cl); !status)
    return fail("brdf-opt", status.error());
  if (cl.has("--list-passes")) {
    for (const PassInfo &p : registeredPasses())
      std::cout << p.name << "\t" << p.description << "\n";
    return 0;
  }
  if (cl.positional().size() != 1)
    return fail("brdf-opt", cl.positional().empty() ? "no input file (see --help)" : "more than one input file");
  if (Status status = refuseOutputOverInput(cl.value("-o").value_or("-"), cl.positional()[0]); !status)
    return fail("brdf-opt", status.error());
  LoadedModule m = loadModule(cl.positional()[0], std::cerr);
  if (!m.function)
    return 1;
  if (Status status = runPipelineFromCommandLine(cl, *m.function); !status)
    return fail("brdf-opt", status.error());
  if (Status status = writeFileAtomically(cl.value("-o").value_or("-"), printFunction(*m.function)); !status)
    return fail("brdf-opt", status.error());
  return 0;
}

int main(int argc, char **argv) { return runTool("brdf-opt", argc, argv, toolMain); }

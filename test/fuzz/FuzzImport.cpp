// libFuzzer harness: any bytes as a BRDF Explorer file, through glslang's
// AST into this project's language and IR (brdf-import's path), then the
// oracles of FuzzOracles.h; and back out: what imported is printed by the
// brdf-explorer target, and that file imports again to the same values.
// (The targets are fuzz-frontend's and fuzz-ir's: FuzzOracles.h.)
#include "FuzzOracles.h"
#include "brdf/BrdfExplorerImport.h"
#include "brdf/Diagnostic.h"
#include "brdf/Interpreter.h"
#include "brdf/IRPrinter.h"
#include "brdf/Target.h"
#include <cmath>
#include <cstdint>
#include <string>

namespace {

using namespace brdf;

FrontendOptions limitedOptions() {
  FrontendOptions options;
  options.defaultName = "fuzz";
  // As in fuzz-frontend: the limit is tested at its documented size
  // (test/Import); a small one keeps one input under libFuzzer's -timeout.
  options.maxExpandedOperations = 20000;
  return options;
}

// The brdf-explorer target's file of `f` imports to a function with the
// same parameters whose values agree at a few directions.
void checkExportReimports(const Function &f) {
  std::unique_ptr<Target> explorer = createTarget("brdf-explorer");
  TargetOptions options;
  Expected<std::string> text = explorer->emit(f, options);
  if (!text)
    return; // the target refuses what it cannot express, with an error
  SourceBuffer again("fuzz.explorer.brdf", *text);
  DiagnosticEngine diags(&again);
  std::unique_ptr<Function> g = importBrdfExplorer(again, diags, limitedOptions());
  if (!g || diags.hasErrors())
    fuzz::failOracle("the brdf-explorer target wrote a file that does not import", *text);
  if (g->params.size() != f.params.size())
    fuzz::failOracle("the re-imported file has other parameters", *text);
  Interpreter<double> a(f), b(*g);
  std::vector<Vec3d> pa = defaultParamValues(f), pb = defaultParamValues(*g);
  Vec3d i{0.3, 0.2, 0.9327379}, o{-0.4, 0.1, 0.9110434};
  Vec3d va = a.evaluate(i, o, pa), vb = b.evaluate(i, o, pb);
  for (int k = 0; k < 3; ++k) {
    double x = va[size_t(k)], y = vb[size_t(k)];
    if (std::isfinite(x) && std::fabs(x) < 1e30 && std::fabs(x - y) > 1e-5 * std::max(1.0, std::fabs(x)))
      fuzz::failOracle("the re-imported file gives another value",
                       std::to_string(x) + " vs " + std::to_string(y) + "\n" + *text);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  if (size > 4096) // longer inputs spend the time in glslang's preprocessor
    return -1;
  try {
    SourceBuffer source("fuzz.brdf", std::string(reinterpret_cast<const char *>(data), size));
    DiagnosticEngine diags(&source);
    std::unique_ptr<Function> f = importBrdfExplorer(source, diags, limitedOptions());
    if (!f || diags.hasErrors())
      return 0;
    fuzz::checkVerifiesAndRoundTrips(*f);
    fuzz::checkOptimise(*f, false);
    checkExportReimports(*f);
  } catch (const std::exception &e) {
    fuzz::failOracle("an exception escaped the importer", e.what());
  }
  return 0;
}

// libFuzzer harness: any bytes as a .brdf source, through the front end,
// -O2 and every target (the oracles of FuzzOracles.h).
#include "FuzzOracles.h"
#include "brdf/Diagnostic.h"
#include "brdf/Frontend.h"
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  using namespace brdf;
  if (size > 4096) // longer inputs spend the time in the parser, not in finding defects
    return -1;
  try {
    SourceBuffer source("fuzz.brdf", std::string(reinterpret_cast<const char *>(data), size));
    DiagnosticEngine diags(&source);
    FrontendOptions options;
    options.defaultName = "fuzz";
    // The limit itself is tested at its documented size (test/Frontend);
    // here a small one keeps one input from copying a body a million times
    // under ASan (over libFuzzer's -timeout on a loaded machine).
    options.maxExpandedOperations = 20000;
    std::unique_ptr<Function> f = compileSource(source, diags, options);
    if (!f || diags.hasErrors())
      return 0;
    fuzz::checkVerifiesAndRoundTrips(*f);
    fuzz::checkOptimiseAndEmit(*f, false);
  } catch (const std::exception &e) {
    fuzz::failOracle("an exception escaped the library", e.what());
  }
  return 0;
}

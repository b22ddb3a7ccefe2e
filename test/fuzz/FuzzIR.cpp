// libFuzzer harness: any bytes as textual IR, through the parser, the
// verifier and every pass alone, then -O2 and every target.
#include "FuzzOracles.h"
#include "brdf/Diagnostic.h"
#include "brdf/IRParser.h"
#include "brdf/IRVerifier.h"
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  using namespace brdf;
  if (size > 4096)
    return -1;
  try {
    SourceBuffer source("fuzz.bir", std::string(reinterpret_cast<const char *>(data), size));
    DiagnosticEngine diags(&source);
    std::unique_ptr<Function> f = parseIR(source, diags);
    // The tools reject what does not verify (ModuleLoader); so does this.
    if (!f || diags.hasErrors() || !verifyFunction(*f).empty())
      return 0;
    fuzz::checkVerifiesAndRoundTrips(*f);
    fuzz::checkOptimiseAndEmit(*f, true);
  } catch (const std::exception &e) {
    fuzz::failOracle("an exception escaped the library", e.what());
  }
  return 0;
}

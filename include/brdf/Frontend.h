// The frontend: BRDF language source (language.md) to verified IR.
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Function.h"
#include <memory>
#include <string>

namespace brdf {

struct FrontendOptions {
  // The BRDF's name when the source has no @name: usually the file stem.
  std::string defaultName = "brdf";
  // The most operations that expanding user functions may produce before
  // the compile stops with an error (docs/reliability.md). The fuzz
  // harness lowers it: a 4 KiB input that copies a body a million times
  // spends its time copying, not finding defects.
  size_t maxExpandedOperations = 1000000;
  // -Wno-NAME, -Werror, ...: which warnings are reported, and which are errors.
  WarningPolicy warnings = {};
};

// Returns null when the source has errors; warnings and errors go to diags.
std::unique_ptr<Function> compileSource(const SourceBuffer &source, DiagnosticEngine &diags,
                                        const FrontendOptions &options = {});

// The names the language reserves for its functions (for suggestions and
// for the targets' reflection of what a user may not call a parameter).
const std::vector<std::string> &builtinFunctionNames();

} // namespace brdf

// Reads textual IR (.bir) back into a Function, with its own diagnostics.
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Function.h"
#include <memory>

namespace brdf {

// Returns null when `source` has errors (reported to `diags`). The result
// is not verified: call verifyFunction. `positions`, when given, receives
// where each instruction stands in the .bir text, so that verifier errors
// can point into the file.
std::unique_ptr<Function> parseIR(const SourceBuffer &source, DiagnosticEngine &diags,
                                  std::vector<SourceLocation> *positions = nullptr);

// True when the text looks like IR (its first token is `brdf`), so tools can
// tell a .bir from a .brdf on standard input.
bool looksLikeIR(std::string_view text);

} // namespace brdf

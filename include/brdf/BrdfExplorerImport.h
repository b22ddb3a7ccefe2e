// Import of Disney BRDF Explorer "analytic" .brdf files: the parameters
// block and the GLSL `vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)`,
// parsed by glslang and translated into this project's language
// (docs/tools/brdf-import.md says what is supported).
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Frontend.h"
#include "brdf/Function.h"
#include <memory>
#include <string>
#include <vector>

namespace brdf {

// A BRDF Explorer file in this language's words.
struct BrdfExplorerTranslation {
  std::string source; // a .brdf source of this language; empty when the import failed
  // For each line of `source` (index = line - 1), the place in the BRDF
  // Explorer file it was translated from; invalid for generated lines.
  std::vector<SourceLocation> origins;
};

// Translates `file` (a BRDF Explorer file) into the language; the BRDF is
// named `name`. Diagnostics point into `file`, at the GLSL line and column
// of what could not be translated.
BrdfExplorerTranslation translateBrdfExplorer(const SourceBuffer &file, DiagnosticEngine &diags,
                                              const std::string &name);

// translateBrdfExplorer, then the frontend on the translation: the IR, with
// every instruction's location in `file`. Null on errors. The translation
// goes to `translation` when given.
std::unique_ptr<Function> importBrdfExplorer(const SourceBuffer &file, DiagnosticEngine &diags,
                                             const FrontendOptions &options = {},
                                             BrdfExplorerTranslation *translation = nullptr);

// Lets the module loader (brdf/ModuleLoader.h) import BRDF Explorer files
// with importBrdfExplorer: what brdf-opt, brdf-emit and brdf-eval call first.
void enableBrdfExplorerImport();

} // namespace brdf

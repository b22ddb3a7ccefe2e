// Loads a tool's input: a .brdf source or a .bir IR file (told apart by
// content, so standard input works for both), verified, with diagnostics.
#pragma once
#include "brdf/Diagnostic.h"
#include "brdf/Frontend.h"
#include "brdf/Function.h"
#include <iosfwd>
#include <memory>
#include <string>

namespace brdf {

struct LoadedModule {
  std::shared_ptr<const SourceBuffer> source; // what the diagnostics point into
  std::unique_ptr<Function> function;         // null when loading failed
  std::vector<Diagnostic> diagnostics;        // warnings, and errors when function is null
};

// The warning policy of a tool's command line (-Wno-NAME, -Werror, ...),
// which parseToolCommandLine sets once before the tool loads anything;
// loading without a policy of its own uses it.
const WarningPolicy &toolWarningPolicy();
void setToolWarningPolicy(const WarningPolicy &policy);

// Compiles `text` (a .brdf source or .bir IR, told apart by content) that
// diagnostics call `displayName`, and verifies it. Prints nothing. The
// BRDF is named after the display name's stem unless the source has @name.
LoadedModule loadModuleFromText(const std::string &displayName, std::string text,
                                const WarningPolicy &warnings = toolWarningPolicy());

// Reads `path` ("-" is standard input), compiles or parses it, verifies it,
// and prints every diagnostic to `errors`.
LoadedModule loadModule(const std::string &path, std::ostream &errors);

// The same for text already read from `path` (which names it in
// diagnostics and gives the default function name).
LoadedModule loadModuleFromText(const std::string &path, std::string text, std::ostream &errors);

// Whether `text` is a Disney BRDF Explorer file rather than this language:
// its first line that is neither blank nor a '#' comment is `analytic`, and
// a `::begin` line follows.
bool looksLikeBrdfExplorer(std::string_view text);

// What the loader does with a BRDF Explorer file: import it with this
// (brdf/BrdfExplorerImport.h's enableBrdfExplorerImport installs one) and
// say so in a note; with none installed, an error that names brdf-import.
using BrdfExplorerImporter = std::unique_ptr<Function> (*)(const SourceBuffer &, DiagnosticEngine &,
                                                           const FrontendOptions &);
void setBrdfExplorerImporter(BrdfExplorerImporter importer);

// "materials/blinn-phong.brdf" -> "blinn-phong"; "-" -> "stdin".
std::string fileStem(const std::string &path);

} // namespace brdf

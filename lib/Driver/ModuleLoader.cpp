#include "brdf/ModuleLoader.h"
#include "brdf/TextLines.h"
#include "brdf/Frontend.h"
#include "brdf/FrameDependence.h"
#include "brdf/IRParser.h"
#include "brdf/IRVerifier.h"
#include "brdf/OutputFile.h"
#include <optional>
#include <ostream>

namespace brdf {

static const char *kStdinName = "<stdin>";
static BrdfExplorerImporter brdfExplorerImporter = nullptr;

void setBrdfExplorerImporter(BrdfExplorerImporter importer) { brdfExplorerImporter = importer; }

static WarningPolicy &toolPolicy() {
  static WarningPolicy policy;
  return policy;
}
const WarningPolicy &toolWarningPolicy() { return toolPolicy(); }
void setToolWarningPolicy(const WarningPolicy &policy) { toolPolicy() = policy; }

bool looksLikeBrdfExplorer(std::string_view text) {
  bool header = false, parameters = false;
  forEachContentLine(text, [&](unsigned, std::string_view line) {
    size_t first = line.find_first_not_of(" \t\r"), last = line.find_last_not_of(" \t\r");
    std::string_view word = line.substr(first, last + 1 - first);
    if (!header)
      return header = word == "analytic";
    parameters = word.rfind("::begin", 0) == 0;
    return !parameters;
  });
  return parameters;
}

// The `analytic` line, for the note or the error about the format.
static SourceRange brdfExplorerHeader(const SourceBuffer &source) {
  for (uint32_t n = 1; n <= source.lineCount(); ++n) {
    std::string_view line = source.lineText(n);
    size_t at = line.find("analytic");
    size_t first = line.find_first_not_of(" \t");
    if (at != std::string_view::npos && at == first)
      return SourceRange({n, uint32_t(at + 1)}, {n, uint32_t(at + 9)});
  }
  return SourceRange({1, 1});
}

// The `brdf "name"` line of a .bir file.
static SourceRange irHeader(const SourceBuffer &source) {
  for (uint32_t n = 1; n <= source.lineCount(); ++n) {
    std::string_view line = source.lineText(n);
    size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos && line.compare(first, 4, "brdf") == 0)
      return SourceRange({n, uint32_t(first + 1)}, {n, uint32_t(first + 5)});
  }
  return SourceRange({1, 1});
}

std::string fileStem(const std::string &path) {
  if (path == "-" || path == kStdinName)
    return "stdin";
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

LoadedModule loadModuleFromText(const std::string &displayName, std::string text, const WarningPolicy &warnings) {
  LoadedModule m;
  std::optional<Diagnostic> importNote;
  auto source = std::make_shared<SourceBuffer>(displayName, std::move(text));
  m.source = source;
  DiagnosticEngine diags(source.get());
  diags.setWarningPolicy(warnings);
  if (looksLikeIR(source->text())) {
    std::vector<SourceLocation> positions;
    m.function = parseIR(*source, diags, &positions);
    if (m.function)
      for (const VerifierError &problem : verifyFunction(*m.function)) {
        SourceRange where;
        if (problem.instruction >= 0 && size_t(problem.instruction) < positions.size())
          where = positions[size_t(problem.instruction)];
        diags.error(where, "invalid IR: " + problem.message);
      }
    // The verifier sees T and B read; a value that depends on the frame
    // another way (a component of I) needs the analysis, so it is here.
    if (m.function && !diags.hasErrors() && !m.function->tangentFrame && dependsOnFrame(*m.function))
      diags.error(irHeader(*source), "invalid IR: the function depends on the shading frame (a component of a "
                                     "direction), but its header does not declare it ('tangents' after its name)");
  } else if (looksLikeBrdfExplorer(source->text())) {
    SourceRange header = brdfExplorerHeader(*source);
    if (!brdfExplorerImporter) {
      Diagnostic &d = diags.error(header, "this is a Disney BRDF Explorer file, not the BRDF language");
      DiagnosticEngine::addNote(d, header, "translate it with 'brdf-import " + displayName + " -o OUT.brdf'");
    } else {
      FrontendOptions options;
      options.defaultName = fileStem(displayName);
      options.warnings = warnings;
      m.function = brdfExplorerImporter(*source, diags, options);
      if (m.function) {
        Diagnostic note;
        note.severity = Severity::Note;
        note.range = header;
        note.file = displayName;
        note.message = "a BRDF Explorer file, read as 'brdf-import' translates it (docs/tools/brdf-import.md)";
        importNote = note;
      }
    }
  } else {
    FrontendOptions options;
    options.defaultName = fileStem(displayName);
    options.warnings = warnings;
    m.function = compileSource(*source, diags, options);
  }
  if (m.function && m.function->sourceFile.empty()) {
    size_t slash = displayName.find_last_of('/');
    m.function->sourceFile = displayName.substr(slash == std::string::npos ? 0 : slash + 1);
  }
  if (diags.hasErrors())
    m.function.reset();
  m.diagnostics = diags.diagnostics();
  if (importNote)
    m.diagnostics.insert(m.diagnostics.begin(), *importNote);
  return m;
}

LoadedModule loadModule(const std::string &path, std::ostream &errors) {
  Expected<std::string> text = readWholeFile(path);
  if (!text) {
    Diagnostic unreadable;
    unreadable.message = text.error();
    LoadedModule m;
    m.diagnostics.push_back(unreadable);
    errors << formatDiagnosticReport(m.diagnostics, nullptr);
    return m;
  }
  return loadModuleFromText(path, std::move(*text), errors);
}

LoadedModule loadModuleFromText(const std::string &path, std::string text, std::ostream &errors) {
  LoadedModule m = loadModuleFromText(path == "-" ? kStdinName : path, std::move(text));
  errors << formatDiagnosticReport(m.diagnostics, m.source.get());
  return m;
}

} // namespace brdf

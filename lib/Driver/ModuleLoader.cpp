#include "brdf/ModuleLoader.h"
#include "brdf/Frontend.h"
#include "brdf/IRParser.h"
#include "brdf/IRVerifier.h"
#include "brdf/OutputFile.h"
#include <ostream>

namespace brdf {

static const char *kStdinName = "<stdin>";

std::string fileStem(const std::string &path) {
  if (path == "-" || path == kStdinName)
    return "stdin";
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

LoadedModule loadModuleFromText(const std::string &displayName, std::string text) {
  LoadedModule m;
  auto source = std::make_shared<SourceBuffer>(displayName, std::move(text));
  m.source = source;
  DiagnosticEngine diags(source.get());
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
  } else {
    FrontendOptions options;
    options.defaultName = fileStem(displayName);
    m.function = compileSource(*source, diags, options);
  }
  if (m.function && m.function->sourceFile.empty()) {
    size_t slash = displayName.find_last_of('/');
    m.function->sourceFile = displayName.substr(slash == std::string::npos ? 0 : slash + 1);
  }
  if (diags.hasErrors())
    m.function.reset();
  m.diagnostics = diags.diagnostics();
  return m;
}

LoadedModule loadModule(const std::string &path, std::ostream &errors) {
  std::string text, error;
  if (!readWholeFile(path, text, error)) {
    Diagnostic unreadable;
    unreadable.message = error;
    LoadedModule m;
    m.diagnostics.push_back(unreadable);
    errors << formatDiagnosticReport(m.diagnostics, nullptr);
    return m;
  }
  return loadModuleFromText(path, std::move(text), errors);
}

LoadedModule loadModuleFromText(const std::string &path, std::string text, std::ostream &errors) {
  LoadedModule m = loadModuleFromText(path == "-" ? kStdinName : path, std::move(text));
  errors << formatDiagnosticReport(m.diagnostics, m.source.get());
  return m;
}

} // namespace brdf

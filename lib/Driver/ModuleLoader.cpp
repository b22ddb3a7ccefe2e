#include "brdf/ModuleLoader.h"
#include "brdf/Frontend.h"
#include "brdf/IRParser.h"
#include "brdf/IRVerifier.h"
#include "brdf/OutputFile.h"
#include <ostream>

namespace brdf {

std::string fileStem(const std::string &path) {
  if (path == "-")
    return "stdin";
  size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

LoadedModule loadModule(const std::string &path, std::ostream &errors) {
  std::string text, error;
  if (!readWholeFile(path, text, error)) {
    errors << "error: " << error << "\n";
    return {};
  }
  return loadModuleFromText(path, std::move(text), errors);
}

LoadedModule loadModuleFromText(const std::string &path, std::string text, std::ostream &errors) {
  LoadedModule m;
  m.source = std::make_unique<SourceBuffer>(path == "-" ? "<stdin>" : path, std::move(text));
  DiagnosticEngine diags(m.source.get());
  if (looksLikeIR(m.source->text())) {
    std::vector<SourceLocation> positions;
    m.function = parseIR(*m.source, diags, &positions);
    if (m.function)
      for (const VerifierError &problem : verifyFunction(*m.function)) {
        SourceRange where;
        if (problem.instruction >= 0 && size_t(problem.instruction) < positions.size())
          where = positions[size_t(problem.instruction)];
        diags.error(where, "invalid IR: " + problem.message);
      }
  } else {
    FrontendOptions options;
    options.defaultName = fileStem(path);
    m.function = compileSource(*m.source, diags, options);
  }
  if (m.function && m.function->sourceFile.empty()) {
    size_t slash = path.find_last_of('/');
    m.function->sourceFile = path == "-" ? "<stdin>" : path.substr(slash == std::string::npos ? 0 : slash + 1);
  }
  diags.print(errors);
  if (diags.hasErrors()) {
    m.function.reset();
    unsigned n = diags.errorCount();
    errors << n << (n == 1 ? " error" : " errors") << " generated.\n";
  }
  return m;
}

} // namespace brdf

#include "ApiInternals.h"

namespace brdfc {

namespace {

Severity publicSeverity(brdf::Severity s) {
  switch (s) {
  case brdf::Severity::Note: return Severity::Note;
  case brdf::Severity::Warning: return Severity::Warning;
  case brdf::Severity::Error: return Severity::Error;
  }
  return Severity::Error;
}
brdf::Severity internalSeverity(Severity s) {
  switch (s) {
  case Severity::Note: return brdf::Severity::Note;
  case Severity::Warning: return brdf::Severity::Warning;
  case Severity::Error: return brdf::Severity::Error;
  }
  return brdf::Severity::Error;
}
SourceRange publicRange(const brdf::SourceRange &r) {
  return {{r.begin.line, r.begin.column}, {r.end.line, r.end.column}};
}
brdf::SourceRange internalRange(const SourceRange &r) {
  return {brdf::SourceLocation{r.begin.line, r.begin.column}, brdf::SourceLocation{r.end.line, r.end.column}};
}

Diagnostic publicDiagnostic(const brdf::Diagnostic &d) {
  Diagnostic p;
  p.severity = publicSeverity(d.severity);
  p.range = publicRange(d.range);
  p.message = d.message;
  for (const brdf::Diagnostic &n : d.notes)
    p.notes.push_back(publicDiagnostic(n));
  for (const brdf::FixIt &f : d.fixIts)
    p.fixIts.push_back({publicRange(f.range), f.replacement});
  p.file = d.file;
  if (d.warning)
    p.warning = brdf::warningName(*d.warning);
  return p;
}

brdf::Diagnostic internalDiagnostic(const Diagnostic &p) {
  brdf::Diagnostic d;
  d.severity = internalSeverity(p.severity);
  d.range = internalRange(p.range);
  d.message = p.message;
  for (const Diagnostic &n : p.notes)
    d.notes.push_back(internalDiagnostic(n));
  for (const FixIt &f : p.fixIts)
    d.fixIts.push_back({internalRange(f.range), f.replacement});
  d.file = p.file;
  if (!p.warning.empty())
    d.warning = brdf::findWarning(p.warning);
  return d;
}

} // namespace

Diagnostics::Diagnostics() = default;
Diagnostics::~Diagnostics() = default;
Diagnostics::Diagnostics(const Diagnostics &) = default;
Diagnostics::Diagnostics(Diagnostics &&) noexcept = default;
Diagnostics &Diagnostics::operator=(const Diagnostics &) = default;
Diagnostics &Diagnostics::operator=(Diagnostics &&) noexcept = default;
Diagnostics::Diagnostics(std::vector<Diagnostic> list, std::shared_ptr<const Source> source)
    : list_(std::move(list)), source_(std::move(source)) {}

Diagnostics publicDiagnostics(const std::vector<brdf::Diagnostic> &list,
                              std::shared_ptr<const brdf::SourceBuffer> source) {
  std::vector<Diagnostic> out;
  for (const brdf::Diagnostic &d : list)
    out.push_back(publicDiagnostic(d));
  return Diagnostics(std::move(out), std::make_shared<const Diagnostics::Source>(Diagnostics::Source{std::move(source)}));
}

unsigned Diagnostics::errorCount() const {
  unsigned n = 0;
  for (const Diagnostic &d : list_)
    n += d.severity == Severity::Error;
  return n;
}

void Diagnostics::addError(std::string message) {
  Diagnostic d;
  d.message = std::move(message);
  list_.push_back(std::move(d));
}

// The tools' own formatter, on the same diagnostics (and a caller's own,
// built by hand, as well).
std::string Diagnostics::format() const {
  std::vector<brdf::Diagnostic> list;
  for (const Diagnostic &d : list_)
    list.push_back(internalDiagnostic(d));
  return brdf::formatDiagnosticReport(list, source_ ? source_->buffer.get() : nullptr);
}

} // namespace brdfc

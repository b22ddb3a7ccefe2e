#include "ApiInternals.h"

namespace brdfc {

namespace {

Diagnostic publicDiagnostic(const brdf::Diagnostic &d) {
  Diagnostic p;
  p.severity = d.severity;
  p.range = d.range;
  p.message = d.message;
  for (const brdf::Diagnostic &n : d.notes)
    p.notes.push_back(publicDiagnostic(n));
  p.fixIts = d.fixIts;
  p.file = d.file;
  if (d.warning)
    p.warning = brdf::warningName(*d.warning);
  return p;
}

brdf::Diagnostic internalDiagnostic(const Diagnostic &p) {
  brdf::Diagnostic d;
  d.severity = p.severity;
  d.range = p.range;
  d.message = p.message;
  for (const Diagnostic &n : p.notes)
    d.notes.push_back(internalDiagnostic(n));
  d.fixIts = p.fixIts;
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

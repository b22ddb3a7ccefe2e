#include "brdfc/Diagnostics.h"

namespace brdfc {

void Diagnostics::addError(std::string message) {
  Diagnostic d;
  d.message = std::move(message);
  list_.push_back(std::move(d));
}

std::string Diagnostics::format() const { return brdf::formatDiagnosticReport(list_, source_.get()); }

} // namespace brdfc

#include "brdf/Limits.h"
#include "brdf/SourceBuffer.h"
#include <string>

namespace brdf {

bool checkSourceLimits(const SourceBuffer &source, DiagnosticEngine &diags) {
  const std::string &text = source.text();
  if (text.size() > kMaxSourceBytes) {
    diags.error(SourceRange(), "the source is " + std::to_string(text.size() >> 20) +
                                   " MiB; the limit is 64 MiB (docs/reliability.md)");
    return false;
  }
  uint32_t line = 1;
  for (size_t start = 0; start <= text.size(); ++line) {
    size_t end = text.find('\n', start);
    size_t length = (end == std::string::npos ? text.size() : end) - start;
    if (length > kMaxLineBytes) {
      diags.error(SourceLocation{line, 1}, "line " + std::to_string(line) + " is " + std::to_string(length) +
                                               " bytes long; the limit is 1 MiB a line (docs/reliability.md)");
      return false;
    }
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return true;
}

} // namespace brdf

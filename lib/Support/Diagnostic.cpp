#include "brdf/Diagnostic.h"
#include <algorithm>
#include <climits>
#include <cstdint>
#include <ostream>
#include <sstream>

namespace brdf {

Diagnostic &DiagnosticEngine::add(Severity s, SourceRange range, std::string message) {
  diagnostics_.push_back(Diagnostic{s, range, std::move(message), {}});
  if (s == Severity::Error)
    ++errorCount_;
  else if (s == Severity::Warning)
    ++warningCount_;
  return diagnostics_.back();
}

Diagnostic &DiagnosticEngine::error(SourceRange range, std::string message) {
  return add(Severity::Error, range, std::move(message));
}

Diagnostic &DiagnosticEngine::warning(SourceRange range, std::string message) {
  return add(Severity::Warning, range, std::move(message));
}

void DiagnosticEngine::addNote(Diagnostic &d, SourceRange range, std::string message) {
  d.notes.push_back(Diagnostic{Severity::Note, range, std::move(message), {}});
}

static const char *severityName(Severity s) {
  switch (s) {
  case Severity::Note: return "note";
  case Severity::Warning: return "warning";
  case Severity::Error: return "error";
  }
  return "error";
}

// Echoing the line: control and non-ASCII bytes would garble a terminal (a
// binary file is a valid input), so they print as '?'; tabs stay tabs so the
// caret line below lines up whatever the tab width.
static std::string printable(std::string_view line) {
  std::string out;
  out.reserve(line.size());
  for (unsigned char c : line)
    out += (c == '\t' || (c >= 0x20 && c < 0x7f)) ? char(c) : '?';
  return out;
}

static void printOne(std::ostream &os, const SourceBuffer *buffer, const Diagnostic &d, bool echo = true) {
  if (buffer)
    os << buffer->name() << ':';
  if (d.range.begin.valid())
    os << d.range.begin.line << ':' << d.range.begin.column << ':';
  os << ' ' << severityName(d.severity) << ": " << d.message << '\n';
  if (!buffer || !d.range.begin.valid() || !echo)
    return;
  std::string_view line = buffer->lineText(d.range.begin.line);
  size_t unprintable = 0;
  for (unsigned char c : line)
    unprintable += !(c == '\t' || (c >= 0x20 && c < 0x7f));
  if (line.size() > 400 || unprintable * 4 > line.size())
    return; // a 5 MB line or binary bytes are not worth echoing
  os << printable(line) << '\n';
  uint32_t col = d.range.begin.column;
  uint32_t endCol = d.range.end.line == d.range.begin.line ? d.range.end.column
                                                           : uint32_t(line.size()) + 1;
  std::string marker;
  for (uint32_t c = 1; c < col; ++c)
    marker += (c - 1 < line.size() && line[c - 1] == '\t') ? '\t' : ' ';
  marker += '^';
  for (uint32_t c = col + 1; c < endCol && c <= line.size(); ++c)
    marker += '~';
  os << marker << '\n';
}

void DiagnosticEngine::print(std::ostream &os) const {
  // In source order, whichever stage found them; those without a place last.
  std::vector<const Diagnostic *> ordered;
  for (const Diagnostic &d : diagnostics_)
    ordered.push_back(&d);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Diagnostic *a, const Diagnostic *b) {
    auto key = [](const Diagnostic *d) {
      return std::make_pair(d->range.begin.valid() ? d->range.begin.line : UINT32_MAX, d->range.begin.column);
    };
    return key(a) < key(b);
  });
  for (const Diagnostic *p : ordered) {
    const Diagnostic &d = *p;
    printOne(os, buffer_, d);
    // A note about the same place as its diagnostic needs no second caret.
    for (const Diagnostic &n : d.notes)
      printOne(os, buffer_, n, !(n.range.begin == d.range.begin));
  }
}

std::string DiagnosticEngine::str() const {
  std::ostringstream os;
  print(os);
  return os.str();
}

} // namespace brdf

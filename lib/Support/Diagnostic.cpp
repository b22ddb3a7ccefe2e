#include "brdf/Diagnostic.h"
#include "brdf/Utf8.h"
#include <algorithm>
#include <climits>
#include <cstdint>
#include <ostream>
#include <sstream>

namespace brdf {

Diagnostic &DiagnosticEngine::add(Severity s, SourceRange range, std::string message) {
  Diagnostic d;
  d.severity = s;
  d.range = range;
  d.message = std::move(message);
  if (buffer_)
    d.file = buffer_->name();
  diagnostics_.push_back(std::move(d));
  if (s == Severity::Error)
    ++errorCount_;
  else if (s == Severity::Warning)
    ++warningCount_;
  return diagnostics_.back();
}

Diagnostic &DiagnosticEngine::error(SourceRange range, std::string message) {
  return add(Severity::Error, range, std::move(message));
}

Diagnostic &DiagnosticEngine::warning(Warning which, SourceRange range, std::string message) {
  if (!policy_.enabled(which)) {
    discarded_ = Diagnostic();
    return discarded_;
  }
  Diagnostic &d = add(policy_.isError(which) ? Severity::Error : Severity::Warning, range, std::move(message));
  d.warning = which;
  return d;
}

void DiagnosticEngine::allow(Warning which) {
  policy_.disable(which);
  std::erase_if(diagnostics_, [&](const Diagnostic &d) {
    if (d.warning != which)
      return false;
    --(d.severity == Severity::Error ? errorCount_ : warningCount_);
    return true;
  });
}

void DiagnosticEngine::addNote(Diagnostic &d, SourceRange range, std::string message) {
  Diagnostic note;
  note.severity = Severity::Note;
  note.range = range;
  note.message = std::move(message);
  note.file = d.file;
  d.notes.push_back(std::move(note));
}

void DiagnosticEngine::addFixIt(Diagnostic &d, SourceRange range, std::string replacement) {
  d.fixIts.push_back(FixIt{range, std::move(replacement)});
}

static const char *severityName(Severity s) {
  switch (s) {
  case Severity::Note: return "note";
  case Severity::Warning: return "warning";
  case Severity::Error: return "error";
  }
  return "error";
}

// Echoing the line: control bytes would garble a terminal (a binary file
// is a valid input), so they print as '?'; UTF-8 characters print as
// themselves; tabs stay tabs so the caret line below lines up whatever the
// tab width. A byte-order mark at the start of the file is not shown.
static bool isContinuationByte(unsigned char c) { return (c & 0xC0) == 0x80; }
static bool isByteOrderMark(std::string_view line, size_t i) { return i == 0 && line.substr(0, 3) == "\xEF\xBB\xBF"; }

// The length of the well-formed UTF-8 character at line[i], or 0.
static size_t utf8Length(std::string_view line, size_t i) {
  unsigned char c = (unsigned char)line[i];
  size_t n = (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (n == 0 || i + n > line.size())
    return 0;
  return isValidUtf8(line.substr(i, n)) ? n : 0; // no overlong forms or surrogates either
}

static std::string printable(std::string_view line) {
  std::string out;
  out.reserve(line.size());
  for (size_t i = 0; i < line.size(); ++i) {
    unsigned char c = (unsigned char)line[i];
    if (isByteOrderMark(line, i)) {
      i += 2;
      continue;
    }
    if (c >= 0x80) {
      size_t n = utf8Length(line, i);
      out += n ? std::string(line.substr(i, n)) : "?";
      i += n ? n - 1 : 0;
      continue;
    }
    out += (c == '\t' || (c >= 0x20 && c != 0x7f)) ? char(c) : '?';
  }
  return out;
}

// Columns count bytes inside the compiler; a person counts characters.
// Diagnostics print in source order, so the count goes on from where the
// last one on the same line stopped: 20 000 warnings on one 250 kB line
// cost one pass over it, not one each.
struct ColumnCounter {
  const char *line = nullptr; // the line counted so far
  size_t bytes = 0;           // bytes of it counted
  uint32_t characters = 0;    // characters in those bytes

  uint32_t displayColumn(std::string_view text, uint32_t byteColumn) {
    size_t want = std::min<size_t>(byteColumn - 1, text.size());
    if (text.data() != line || want < bytes) {
      line = text.data();
      bytes = 0;
      characters = 0;
    }
    for (; bytes < want; ++bytes) {
      if (isByteOrderMark(text, bytes)) {
        bytes += 2;
        continue;
      }
      characters += !isContinuationByte((unsigned char)text[bytes]);
    }
    return 1 + characters + (byteColumn > text.size() + 1 ? byteColumn - uint32_t(text.size()) - 1 : 0);
  }
};

// Spaces up to byte column `col` of `line`, one per character, keeping its
// tabs so that what is printed under the line lines up whatever the tab
// width.
static std::string indentTo(std::string_view line, uint32_t col) {
  std::string indent;
  for (uint32_t c = 1; c < col; ++c) {
    if (c - 1 < line.size() && (isContinuationByte((unsigned char)line[c - 1]) || isByteOrderMark(line, c - 1)))
      continue;
    indent += (c - 1 < line.size() && line[c - 1] == '\t') ? '\t' : ' ';
  }
  return indent;
}

static void printOne(std::ostream &os, const SourceBuffer *buffer, const Diagnostic &d, ColumnCounter &columns,
                     bool echo = true) {
  // A diagnostic about another file (or none) is not echoed from this buffer.
  if (buffer && !d.file.empty() && d.file != buffer->name())
    buffer = nullptr;
  std::string_view line = buffer && d.range.begin.valid() ? buffer->lineText(d.range.begin.line) : std::string_view();
  bool placed = false;
  if (!d.file.empty() || buffer) {
    os << (d.file.empty() ? buffer->name() : d.file) << ':';
    placed = true;
  }
  if (d.range.begin.valid()) {
    uint32_t column = buffer ? columns.displayColumn(line, d.range.begin.column) : d.range.begin.column;
    os << d.range.begin.line << ':' << column << ':';
    placed = true;
  }
  os << (placed ? " " : "") << severityName(d.severity) << ": " << d.message;
  if (d.warning)
    os << (d.severity == Severity::Error ? " [-Werror,-W" : " [-W") << warningName(*d.warning) << ']';
  os << '\n';
  if (!buffer || !d.range.begin.valid() || !echo)
    return;
  if (line.size() > 400)
    return; // a 5 MB line is not worth echoing
  size_t unprintable = 0;
  for (unsigned char c : line)
    unprintable += !(c == '\t' || c >= 0x20) || c == 0x7f;
  if (unprintable * 4 > line.size())
    return; // nor are binary bytes
  os << printable(line) << '\n';
  uint32_t col = d.range.begin.column;
  uint32_t endCol = d.range.end.line == d.range.begin.line ? d.range.end.column
                                                           : uint32_t(line.size()) + 1;
  std::string marker = indentTo(line, col) + '^';
  for (uint32_t c = col + 1; c < endCol && c <= line.size(); ++c)
    if (!isContinuationByte((unsigned char)line[c - 1]))
      marker += '~';
  os << marker << '\n';
  for (const FixIt &fix : d.fixIts)
    if (fix.range.begin.line == d.range.begin.line)
      os << indentTo(line, fix.range.begin.column) << printable(fix.replacement) << '\n';
}

unsigned countErrors(const std::vector<Diagnostic> &diagnostics) {
  unsigned n = 0;
  for (const Diagnostic &d : diagnostics)
    n += d.severity == Severity::Error;
  return n;
}

void printDiagnostics(std::ostream &os, const std::vector<Diagnostic> &diagnostics, const SourceBuffer *buffer) {
  // In source order, whichever stage found them; those without a place last.
  std::vector<const Diagnostic *> ordered;
  for (const Diagnostic &d : diagnostics)
    ordered.push_back(&d);
  std::stable_sort(ordered.begin(), ordered.end(), [](const Diagnostic *a, const Diagnostic *b) {
    auto key = [](const Diagnostic *d) {
      return std::make_pair(d->range.begin.valid() ? d->range.begin.line : UINT32_MAX, d->range.begin.column);
    };
    return key(a) < key(b);
  });
  ColumnCounter columns;
  for (const Diagnostic *p : ordered) {
    const Diagnostic &d = *p;
    printOne(os, buffer, d, columns);
    // A note about the same place as its diagnostic needs no second caret.
    for (const Diagnostic &n : d.notes)
      printOne(os, buffer, n, columns, !(n.range.begin == d.range.begin));
  }
}

std::string formatDiagnosticReport(const std::vector<Diagnostic> &diagnostics, const SourceBuffer *buffer) {
  std::ostringstream os;
  printDiagnostics(os, diagnostics, buffer);
  // Only a located diagnostic is counted: a file that cannot be read is one
  // line, as it always was.
  unsigned errors = countErrors(diagnostics);
  bool located = std::any_of(diagnostics.begin(), diagnostics.end(),
                             [](const Diagnostic &d) { return d.range.begin.valid() || !d.file.empty(); });
  if (errors && located)
    os << errors << (errors == 1 ? " error" : " errors") << " generated.\n";
  return os.str();
}

void DiagnosticEngine::print(std::ostream &os) const { printDiagnostics(os, diagnostics_, buffer_); }

std::string DiagnosticEngine::str() const {
  std::ostringstream os;
  print(os);
  return os.str();
}

} // namespace brdf

// Diagnostics as data: what went wrong, where (file, line, column, range),
// notes and suggested edits, and the exact text the tools print for them.
// Part of the installed API: it includes nothing of the compiler's own
// headers, so the compiler may change inside without breaking a build.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace brdfc {

enum class Severity { Note, Warning, Error };

// Lines and columns count from 1 (columns count bytes, as compilers do);
// line 0 means "no place in a source". The compiler's own diagnostics use
// these types too (brdf/SourceBuffer.h, brdf/Diagnostic.h).
struct SourceLocation {
  uint32_t line = 0;
  uint32_t column = 0;
  bool valid() const { return line != 0; }
  friend bool operator==(const SourceLocation &, const SourceLocation &) = default;
};

// A half-open span on one or more lines: `end` is one past the last byte.
struct SourceRange {
  SourceLocation begin;
  SourceLocation end;
  SourceRange() = default;
  SourceRange(SourceLocation b) : begin(b), end{b.line, b.column + 1} {}
  SourceRange(SourceLocation b, SourceLocation e) : begin(b), end(e) {}
};

// A suggested edit: replace the text of `range` by `replacement` (an empty
// range inserts).
struct FixIt {
  SourceRange range;
  std::string replacement;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;
  std::string message;
  std::vector<Diagnostic> notes; // printed after the diagnostic, in order
  std::vector<FixIt> fixIts;
  std::string file; // the source's display name; "" when there is none
  // A named warning's name, as the -W options spell it ("shadow-builtin"),
  // also on a warning -Werror made an error; "" for any other diagnostic.
  std::string warning;

  uint32_t line() const { return range.begin.line; }
  uint32_t column() const { return range.begin.column; }
};

class Diagnostics {
public:
  Diagnostics();
  ~Diagnostics();
  Diagnostics(const Diagnostics &);
  Diagnostics(Diagnostics &&) noexcept;
  Diagnostics &operator=(const Diagnostics &);
  Diagnostics &operator=(Diagnostics &&) noexcept;

  const std::vector<Diagnostic> &all() const { return list_; }
  std::vector<Diagnostic>::const_iterator begin() const { return list_.begin(); }
  std::vector<Diagnostic>::const_iterator end() const { return list_.end(); }
  size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }
  bool hasErrors() const { return errorCount() != 0; }
  unsigned errorCount() const;

  // An error with no place in a source (an unknown target, a bad option).
  void addError(std::string message);

  // The text the command-line tools print on standard error for these
  // diagnostics: file:line:col, the source line, a caret, notes, fix-its,
  // and "N errors generated." after a source that does not compile.
  std::string format() const;

  // The compiler's side (the source text the format echoes); opaque here.
  struct Source;
  Diagnostics(std::vector<Diagnostic> list, std::shared_ptr<const Source> source);
  const std::shared_ptr<const Source> &source() const { return source_; }

private:
  std::vector<Diagnostic> list_;
  std::shared_ptr<const Source> source_;
};

} // namespace brdfc

// Diagnostics as values: every stage reports into a DiagnosticEngine and the
// tool decides how to print them (file:line:col, the line, a caret).
#pragma once
#include "brdf/SourceBuffer.h"
#include "brdf/WarningPolicy.h"
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

// As the public API has them (include/brdfc/Diagnostics.h): a suggested
// edit replaces the text of `range` by `replacement` (an empty range
// inserts), printed under the caret line as clang prints its fix-its.
using brdfc::FixIt;
using brdfc::Severity;

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;
  std::string message;
  std::vector<Diagnostic> notes; // printed after the diagnostic, in order
  std::vector<FixIt> fixIts;
  std::string file; // the source's display name; "" when there is none
  // A warning's name (Warnings.def), also on a warning -Werror made an
  // error; printed after the message as clang does: "[-Wshadow-builtin]",
  // "[-Werror,-Wshadow-builtin]".
  std::optional<Warning> warning;

  uint32_t line() const { return range.begin.line; }
  uint32_t column() const { return range.begin.column; }
};

// The one formatter for diagnostics, used by the tools and the public API:
// each diagnostic clang-style ("file:line:col: error: msg", the source line
// from `buffer` when given, a caret or a ~~~ underline, fix-its), in source
// order, its notes after it.
void printDiagnostics(std::ostream &os, const std::vector<Diagnostic> &diagnostics, const SourceBuffer *buffer);
// As printDiagnostics, then "N errors generated." when there are errors:
// exactly what a tool prints for an input that does not compile.
std::string formatDiagnosticReport(const std::vector<Diagnostic> &diagnostics, const SourceBuffer *buffer);
unsigned countErrors(const std::vector<Diagnostic> &diagnostics);

class DiagnosticEngine {
public:
  explicit DiagnosticEngine(const SourceBuffer *buffer = nullptr) : buffer_(buffer) {}

  void setBuffer(const SourceBuffer *buffer) { buffer_ = buffer; }
  const SourceBuffer *buffer() const { return buffer_; }

  // Each returns the diagnostic so the caller can attach notes. A warning
  // the policy turns off still returns one, which nothing prints.
  Diagnostic &error(SourceRange range, std::string message);
  Diagnostic &warning(Warning which, SourceRange range, std::string message);

  // What the command line or the API asked for; applies to the warnings
  // given after it is set.
  void setWarningPolicy(const WarningPolicy &policy) { policy_ = policy; }
  const WarningPolicy &warningPolicy() const { return policy_; }
  // A file's `@allow NAME`: turns the warning off for this source, and
  // drops those given already (the scanner's, which run before the
  // directives are read).
  void allow(Warning which);
  static void addNote(Diagnostic &d, SourceRange range, std::string message);
  static void addFixIt(Diagnostic &d, SourceRange range, std::string replacement);

  bool hasErrors() const { return errorCount_ != 0; }
  unsigned errorCount() const { return errorCount_; }
  unsigned warningCount() const { return warningCount_; }
  // Past this many errors a stage should stop: later ones are usually noise.
  bool tooManyErrors() const { return errorCount_ >= errorLimit_; }
  void setErrorLimit(unsigned limit) { errorLimit_ = limit; }

  const std::vector<Diagnostic> &diagnostics() const { return diagnostics_; }

  // Renders every diagnostic clang-style: "file:line:col: error: msg", the
  // source line and a caret (or a ~~~ underline over the whole range).
  void print(std::ostream &os) const;
  std::string str() const;

private:
  Diagnostic &add(Severity s, SourceRange range, std::string message);

  const SourceBuffer *buffer_;
  WarningPolicy policy_;
  Diagnostic discarded_; // what a turned-off warning returns
  std::vector<Diagnostic> diagnostics_;
  unsigned errorCount_ = 0;
  unsigned warningCount_ = 0;
  unsigned errorLimit_ = 20;
};

} // namespace brdf

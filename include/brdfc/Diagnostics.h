// Diagnostics as data: what went wrong, where (file, line, column, range),
// notes and suggested edits, and the exact text the tools print for them.
#pragma once
#include "brdf/Diagnostic.h"
#include <memory>
#include <string>
#include <vector>

namespace brdfc {

using brdf::Diagnostic; // severity, file, range (line(), column()), message, notes, fixIts
using brdf::FixIt;
using brdf::Severity;
using brdf::SourceLocation;
using brdf::SourceRange;

class Diagnostics {
public:
  Diagnostics() = default;
  Diagnostics(std::vector<Diagnostic> list, std::shared_ptr<const brdf::SourceBuffer> source)
      : list_(std::move(list)), source_(std::move(source)) {}

  const std::vector<Diagnostic> &all() const { return list_; }
  std::vector<Diagnostic>::const_iterator begin() const { return list_.begin(); }
  std::vector<Diagnostic>::const_iterator end() const { return list_.end(); }
  size_t size() const { return list_.size(); }
  bool empty() const { return list_.empty(); }
  bool hasErrors() const { return errorCount() != 0; }
  unsigned errorCount() const { return brdf::countErrors(list_); }

  // An error with no place in a source (an unknown target, a bad option).
  void addError(std::string message);

  // The text the command-line tools print on standard error for these
  // diagnostics: file:line:col, the source line, a caret, notes, fix-its,
  // and "N errors generated." after a source that does not compile.
  std::string format() const;

private:
  std::vector<Diagnostic> list_;
  std::shared_ptr<const brdf::SourceBuffer> source_; // for echoing lines
};

} // namespace brdfc

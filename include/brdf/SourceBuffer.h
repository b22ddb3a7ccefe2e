// A source file held in memory, with the line table diagnostics need.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// Lines and columns count from 1; columns count bytes, as compilers do.
struct SourceLocation {
  uint32_t line = 0;
  uint32_t column = 0;
  bool valid() const { return line != 0; }
  friend bool operator==(const SourceLocation &, const SourceLocation &) = default;
};

// A half-open span on one or more lines; `end` is one past the last byte.
struct SourceRange {
  SourceLocation begin;
  SourceLocation end;
  SourceRange() = default;
  SourceRange(SourceLocation b) : begin(b), end{b.line, b.column + 1} {}
  SourceRange(SourceLocation b, SourceLocation e) : begin(b), end(e) {}
};

class SourceBuffer {
public:
  SourceBuffer(std::string name, std::string text);

  const std::string &name() const { return name_; }
  const std::string &text() const { return text_; }
  // The text of line `line` without its newline; empty when out of range.
  std::string_view lineText(uint32_t line) const;
  uint32_t lineCount() const { return uint32_t(lineStarts_.size()); }

private:
  std::string name_;
  std::string text_;
  std::vector<size_t> lineStarts_;
};

} // namespace brdf

// A source file held in memory, with the line table diagnostics need.
#pragma once
#include "brdfc/Diagnostics.h"
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// The public API's source positions are the compiler's own.
using brdfc::SourceLocation;
using brdfc::SourceRange;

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

// The lines of a text that hold something: line-oriented inputs (brdf-eval's
// direction lists, a BRDF Explorer file's header) skip blank lines and '#'
// comments alike, so they read lines the same way.
#pragma once
#include <string_view>

namespace brdf {

// Calls `visit(number, line)` for every line of `text` that is not blank and
// does not start (after blanks) with '#', numbering lines from 1; stops
// early, returning false, when `visit` returns false.
template <class Visit> bool forEachContentLine(std::string_view text, Visit visit) {
  size_t start = 0;
  for (unsigned number = 1; start < text.size(); ++number) {
    size_t end = text.find('\n', start);
    std::string_view line = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
    start = end == std::string_view::npos ? text.size() : end + 1;
    size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos || line[first] == '#')
      continue;
    if (!visit(number, line))
      return false;
  }
  return true;
}

} // namespace brdf

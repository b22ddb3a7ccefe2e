#include "TypeNameFamily.h"

namespace brdf {
namespace {

bool inRange(char c, char lo, char hi) { return c >= lo && c <= hi; }

bool matrixShape(std::string_view rest, char lo, char hi) {
  return (rest.size() == 1 && inRange(rest[0], lo, hi)) ||
         (rest.size() == 3 && inRange(rest[0], lo, hi) && rest[1] == 'x' && inRange(rest[2], lo, hi));
}

bool hasShape(std::string_view rest, TypeNameShape shape) {
  switch (shape) {
  case TypeNameShape::Nothing: return rest.empty();
  case TypeNameShape::Size2To4: return rest.size() == 1 && inRange(rest[0], '2', '4');
  case TypeNameShape::Size2To4Matrix: return matrixShape(rest, '2', '4');
  case TypeNameShape::Size1To4Matrix: return matrixShape(rest, '1', '4');
  case TypeNameShape::UpperOrDigitThenAnything:
    return !rest.empty() && (inRange(rest[0], '0', '9') || inRange(rest[0], 'A', 'Z'));
  case TypeNameShape::UpperDigitOrUnderscoreThenAnything:
    return !rest.empty() && (inRange(rest[0], '0', '9') || inRange(rest[0], 'A', 'Z') || rest[0] == '_');
  }
  return false;
}

} // namespace

bool matchesTypeNameFamily(std::string_view name, std::initializer_list<std::string_view> prefixes,
                           std::string_view stem, TypeNameShape shape) {
  for (std::string_view prefix : prefixes) {
    if (name.substr(0, prefix.size()) != prefix)
      continue;
    std::string_view rest = name.substr(prefix.size());
    if (rest.substr(0, stem.size()) == stem && hasShape(rest.substr(stem.size()), shape))
      return true;
  }
  return false;
}

} // namespace brdf

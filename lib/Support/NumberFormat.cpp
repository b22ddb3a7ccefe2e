#include "brdf/NumberFormat.h"
#include <charconv>
#include <cmath>
#include <cstdio>

namespace brdf {

std::string formatShortest(double value) {
  if (std::isnan(value))
    return "nan";
  if (std::isinf(value))
    return value > 0 ? "inf" : "-inf";
  char buf[64];
  auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

std::string formatFloatLiteral(double value) {
  std::string s = formatShortest(value);
  if (s.find_first_of(".en") == std::string::npos)
    s += ".0";
  return s;
}

std::string formatFull(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

} // namespace brdf

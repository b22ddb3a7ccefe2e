// Reflection as data: a BRDF's parameters (with their names in one
// target's code), the builtin vectors it reads, its entry point. The same
// content as the target's --emit=reflection JSON, which it also keeps.
#pragma once
#include "brdf/Function.h"
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brdfc {

using brdf::ParamKind;

struct ParameterReflection {
  std::string name;    // as the source declares it
  std::string uniform; // its name in the target's code (uniform, member, ...)
  ParamKind kind = ParamKind::Float;
  std::array<double, 3> defaultValue{}; // [0] for a float or bool (1 or 0)
  std::optional<std::pair<double, double>> range;
  bool implicit = false; // used but never declared (paper compatibility)
};

struct Reflection {
  std::string name;     // the BRDF's name
  std::string target;   // the target whose names these are
  std::string function; // the entry point (function or namespace) in that target
  bool cosineIncluded = false;
  std::vector<ParameterReflection> parameters;
  std::vector<std::string> builtins; // "I", "O", "N", ... in that order
  std::string json;                  // the target's reflection JSON text
};

} // namespace brdfc

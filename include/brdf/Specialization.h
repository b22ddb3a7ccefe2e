// Specialisation: binding parameters to constants (brdf-opt --bind,
// brdf-emit --scene), so constant folding and dead-code elimination remove
// whole lobes and the uniforms and builtins only they used.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include <array>
#include <string>
#include <vector>

namespace brdf {

struct ParameterBinding {
  unsigned index;              // into Function::params at the time of binding
  std::array<double, 3> value; // [0] for a float or bool
};

// Parses "NAME=VALUE" or "NAME=r,g,b" against f's parameters, or fails
// naming the parameter (with the known ones when it is unknown).
Status parseParameterAssignment(const Function &f, const std::string &text, ParameterBinding &binding);

// Checks a value against the parameter's declared range (each component
// of a colour). Fails with an error.
Status checkParameterRange(const Function &f, const ParameterBinding &binding);

// Replaces every `param` instruction of each bound parameter by a constant
// and removes the parameters from the function.
void bindParameters(Function &f, const std::vector<ParameterBinding> &bindings);

} // namespace brdf

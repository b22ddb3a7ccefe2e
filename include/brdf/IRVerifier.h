// Checks the IR's invariants: types, uses after definitions, one result.
#pragma once
#include "brdf/Function.h"
#include <string>
#include <vector>

namespace brdf {

struct VerifierError {
  long instruction = -1; // index into Function::body, or -1 for the whole function
  std::string message;   // names the instruction or parameter it is about
};

// What is wrong with a parameter's default or range, as the language
// would reject it (not finite, outside the range, an empty range, a bool
// that is not 0 or 1); an empty message when nothing is.
struct ParameterProblem {
  std::string message;
  bool aboutRange = false; // else about the default
};
ParameterProblem checkParameterValues(const Parameter &p);

// Returns one error per broken invariant; empty when the function is valid.
std::vector<VerifierError> verifyFunction(const Function &f);

} // namespace brdf

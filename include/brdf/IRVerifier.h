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

// Returns one error per broken invariant; empty when the function is valid.
std::vector<VerifierError> verifyFunction(const Function &f);

} // namespace brdf

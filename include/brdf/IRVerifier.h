// Checks the IR's invariants: types, uses after definitions, one result.
#pragma once
#include "brdf/Function.h"
#include <string>
#include <vector>

namespace brdf {

// Returns one message per broken invariant; empty when the function is valid.
std::vector<std::string> verifyFunction(const Function &f);

} // namespace brdf

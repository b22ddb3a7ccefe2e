// An instruction written back as a source-like expression, for diagnostics
// and remarks that must name a value the way the user wrote it:
// "division by `4 * N.I * N.O`". Values the source named (variables) print
// as their names below the top level; deep trees are cut with "...".
#pragma once
#include "brdf/Function.h"
#include <string>

namespace brdf {

std::string describeExpression(const Function &f, const Instruction *inst, unsigned maxDepth = 4);

} // namespace brdf

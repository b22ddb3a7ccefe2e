// The derivative transform: forward-mode differentiation of the IR with
// respect to parameters. It adds to the function, beside its result, one
// Partial per parameter component (a colour has three), each the result's
// derivative; the passes that run after it share the work between value and
// gradient (CSE), as they see one function. Each opcode's rule is the
// Derivative column of its row in brdf/Opcodes.def; docs/derivatives.md
// states the value at kinks and domain edges.
#pragma once
#include "brdf/Expected.h"
#include "brdf/Function.h"
#include "brdf/Pass.h"
#include <string>
#include <vector>

namespace brdf {

// The parameters `names` names (every float and colour parameter when it
// is empty), as indices into f.params, in declaration order; an unknown
// name (with a suggestion), a bool, or a name given twice is an error.
Expected<std::vector<unsigned>> gradientParameters(const Function &f, const std::vector<std::string> &names);

// Adds the partials of f's result with respect to the parameters `names`
// chooses (gradientParameters). fresnel(f0, c) is first expanded as
// `options.fresnel` says (the fresnel-inline pass), so the derivative is
// that of the value every -O level computes. A function that has partials
// already (a .bir brdf-opt --gradient wrote) is left as it is if they are
// those asked for; otherwise, or if a name is wrong, it fails.
Status differentiate(Function &f, const std::vector<std::string> &names, const PassOptions &options = {});

// "alpha", or "kd.r" for component 0 of colour kd: how tools and generated
// code name a partial.
std::string partialName(const Function &f, const Partial &d);

} // namespace brdf

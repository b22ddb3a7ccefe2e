// An upper bound on |value| for every instruction, from what the language
// guarantees (builtins other than H are unit vectors; parameters stay in
// their declared ranges). A finite bound proves the value is finite and
// not NaN, which is what lets instsimplify rewrite x*0 to 0 exactly.
#pragma once
#include "brdf/InstructionMap.h"

namespace brdf {

// +inf where nothing is known (H, division, pow, sqrt, log, exp, ...), and
// for an instruction created after the analysis ran.
InstructionMap<double> computeMagnitudeBounds(const Function &f);

} // namespace brdf

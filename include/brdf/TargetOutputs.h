// The files a target writes for one BRDF, by the target's name: what a
// scene writes per material and what the library's emitAll returns. Each
// target says which (Target::outputs, brdf/Target.h).
#pragma once
#include "brdf/Target.h"
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

// Empty for a name no target has.
std::vector<TargetOutput> targetOutputs(std::string_view target, const std::string &profile);

} // namespace brdf

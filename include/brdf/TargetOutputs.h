// The files a target writes for one BRDF (a GLSL pair, an HLSL pair, a C++
// header...), each a suffix for the BRDF's name and the options that emit
// it: what a scene writes per material and what the library's emitAll
// returns.
#pragma once
#include "brdf/Target.h"
#include <string>
#include <string_view>
#include <vector>

namespace brdf {

struct TargetOutput {
  std::string suffix; // ".frag", ".330.frag", ".ps.hlsl", ".h", Unity ".hlsl", Unreal ".ush" and ".custom-node.hlsl"
  TargetOptions options;
};

// `profile` is the target's dialect ("" for its default); it appears in
// the suffix when given so that two dialects can share a folder.
std::vector<TargetOutput> targetOutputs(std::string_view target, const std::string &profile);

} // namespace brdf

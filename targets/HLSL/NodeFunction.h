// The BRDF as an HLSL function that takes every parameter as an argument,
// for engines whose material graphs wire the values into a node: Unity
// Shader Graph's Custom Function and Unreal's Custom node. No globals, so
// it drops into the engine's own shader next to its own constant buffers.
#pragma once
#include "CLikeEmitter.h"
#include "brdf/Function.h"
#include "brdf/Target.h"
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace brdf {

struct NodeFunction {
  std::string entry;       // "brdf_blinn_phong", after --prefix
  std::string definitions; // the helpers, each in its own #ifndef guard, then the function
  std::vector<CLikeEmitter::Argument> arguments; // I, O, N[, T, B], then every parameter
  std::vector<std::string> parameterNames;       // each parameter's argument name

  // "brdf_blinn_phong(I, O, N, kd, ks, c)": the call with the arguments' own names.
  std::string call() const;
  // The arguments as JSON for the reflection: [{"name": "I", "type": "float3"}, ...].
  nlohmann::ordered_json argumentsJson() const;
};

// `targetName` ("Unity") words the errors: there are no profiles, no
// vertex stage and no --params=struct. `reserved` are names the engine's
// wrapper uses (Unity's `Out`), which no argument or local may take.
Expected<NodeFunction> emitNodeFunction(const Function &f, const TargetOptions &options,
                                        const std::string &targetName, const std::vector<std::string> &reserved);

// "BRDF_BLINN_PHONG_USH" for the entry and a suffix: an include guard.
std::string includeGuardMacro(const std::string &entry, const std::string &suffix);

} // namespace brdf

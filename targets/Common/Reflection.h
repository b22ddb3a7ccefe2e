// The reflection JSON every target emits with --emit=reflection: the
// BRDF's name, parameters (name, type, default, range, the name of its
// uniform in this target, its doc comment, the widget and scale a material
// UI should give it, its offset in the parameter buffer) and the builtin
// vectors it reads, so that an engine can build sliders and fill buffers
// without knowing the shader. The schema: docs/targets.md, "Reflection".
#pragma once
#include "ParameterLayout.h"
#include "brdf/Function.h"
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace brdf {

// The uniform block or constant buffer that holds the parameters, where a
// target declares one.
struct ParameterBuffer {
  std::string name;    // the block's or cbuffer's name in the code
  BufferLayout layout;
  std::string binding; // HLSL's register ("b0"); "" where the engine assigns it
  ParameterBufferLayout placement;
};

// `uniformNames[i]` is parameter i's name in the target's code: a uniform,
// or a member of `parameterStruct` when the parameters are passed as one.
nlohmann::ordered_json reflect(const Function &f, const std::string &targetName, const std::string &entryPoint,
                               const std::vector<std::string> &uniformNames, const std::string &parameterStruct = "",
                               const ParameterBuffer *buffer = nullptr);

} // namespace brdf

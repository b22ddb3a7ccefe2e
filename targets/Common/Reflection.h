// The reflection JSON every target emits with --emit=reflection: the
// BRDF's name, parameters (name, type, default, range, the name of its
// uniform in this target) and the builtin vectors it reads, so that an
// engine can build sliders without knowing the shader.
#pragma once
#include "brdf/Function.h"
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace brdf {

// `uniformNames[i]` is parameter i's name in the target's code: a uniform,
// or a member of `parameterStruct` when the parameters are passed as one.
nlohmann::ordered_json reflect(const Function &f, const std::string &targetName, const std::string &entryPoint,
                               const std::vector<std::string> &uniformNames, const std::string &parameterStruct = "");

} // namespace brdf

// Validates generated shaders with glslang's C++ API, as the reference
// front end for GLSL (and, through its HLSL front end, for HLSL).
#pragma once
#include <string>

namespace brdf::test {

enum class ShaderLanguage { GLSL, HLSL };
enum class ShaderKind { Vertex, Fragment };

struct ValidationResult {
  bool ok = false;
  std::string log; // glslang's info log when !ok
};

ValidationResult validateShader(const std::string &source, ShaderLanguage language, ShaderKind kind,
                                const std::string &entryPoint = "main");

// Compiles and links a vertex + fragment pair into one program, which also
// checks that the stages' interfaces match.
ValidationResult validateProgram(const std::string &vertex, const std::string &fragment);

// Compiles on to SPIR-V (desktop GLSL under OpenGL rules with locations and
// bindings assigned automatically; HLSL under Vulkan rules) and runs the
// SPIR-V validator of spirv-tools on the module.
ValidationResult validateSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                               const std::string &entryPoint = "main");

} // namespace brdf::test

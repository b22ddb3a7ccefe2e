// Validates generated shaders with glslang's C++ API, as the reference
// front end for GLSL (and, through its HLSL front end, for HLSL).
#pragma once
#include <string>
#include <vector>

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
// SPIR-V validator of spirv-tools on the module (HLSL with relaxed block
// layout: its constant-buffer packing needs it).
ValidationResult validateSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                               const std::string &entryPoint = "main");

// The SPIR-V of validateSpirv's compile, for tools that read it on
// (spirv-cross, to run an HLSL shader on OpenGL).
ValidationResult compileToSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                                const std::string &entryPoint, std::vector<unsigned> &spirv);

// A shader's uniform blocks (HLSL: constant buffers) and their members'
// byte offsets as glslang lays them out: GLSL's from its reflection API
// (each block's layout, std140), HLSL's from the Offset decorations of the
// SPIR-V it compiles to (HLSL's packing). Every member is listed, read or
// not.
struct BlockReflection {
  bool ok = false;
  std::string log; // glslang's log when !ok
  struct Block {
    std::string name;
    int size; // bytes to the last member's end (not rounded up to 16)
  };
  struct Member {
    std::string name;  // "kd", or "brdf_parameters.kd" inside a struct
    std::string block; // the block's name
    int offset;        // bytes from the block's start
  };
  std::vector<Block> blocks;
  std::vector<Member> members;
};
BlockReflection reflectBlocks(const std::string &source, ShaderLanguage language, ShaderKind kind,
                              const std::string &entryPoint = "main");

} // namespace brdf::test

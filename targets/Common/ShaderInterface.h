// What a shader pair must pass from vertex to fragment stage for one BRDF:
// the interface (I, O and N always, the tangent frame when the function
// takes it), so the pair, like the function, is the same at every -O level.
#pragma once
#include "brdf/Function.h"
#include <string>

namespace brdf {

struct ShaderInterface {
  bool position = false; // world position, for I (toward the light) and O (toward the eye)
  bool normal = false;
  bool tangentFrame = false; // T and B
  bool usesLightDirection = false;
  bool usesViewDirection = false;

  static ShaderInterface forFunction(const Function &f);
};

// Where a fragment (pixel) shader finds its inputs, in the target's spelling.
struct ShaderInputNames {
  std::string declaration; // how a vec3 local is declared: "vec3", "float3", WGSL's "let"
  std::string position;   // the interpolated world position
  std::string normal, tangent, bitangent;
  // The light and camera uniforms (WGSL's are members of its scene buffer).
  std::string lightPosition = "brdf_LightPosition", cameraPosition = "brdf_CameraPosition",
              lightIntensity = "brdf_LightIntensity";
  // Where the engine gives the directions themselves (Godot's LIGHT and
  // VIEW), I and O are these, normalised, and no position is needed.
  std::string lightDirection{}, viewDirection{};
};

// The fragment shader's lines that compute the builtins the BRDF reads
// (N, I, O from the light and camera uniforms, H, R, T, B), then
// `VEC3 value = entry(...)`, and the radiance expression to output:
// value * max(dot(N, I), 0) * brdf_LightIntensity, or without the cosine
// for an @cosine file.
struct ShaderBody {
  std::string statements;
  std::string radiance;
};
// `parameters` is the struct argument under --params=struct, or "".
ShaderBody shaderBody(const Function &f, const ShaderInputNames &names, const std::string &entry,
                      const std::string &parameters = "");

} // namespace brdf

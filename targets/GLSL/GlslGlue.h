// GLSL's names and declarations for the shared shader glue (ShaderGlue.h):
// the GLSL target's pair, and the three.js and Godot targets, which are
// GLSL with their engine's names for some of the values.
#pragma once
#include "ShaderGlue.h"

namespace brdf {

class GlslGlue : public ShaderGlue {
public:
  GlslGlue() : ShaderGlue({"vec3", "vec4", "mat3", "mat4"}) {}
  // brdf_Position, brdf_vWorldPosition, brdf_LightPosition.
  std::string input(VertexInput v) const override { return "brdf_" + capitalized(nameOf(v)); }
  std::string varyingOut(Varying v) const override { return "brdf_v" + capitalized(nameOf(v)); }
  std::string varyingIn(Varying v) const override { return varyingOut(v); }
  std::string scene(SceneValue v) const override { return sceneGlobalName(v); }
  std::string clipPosition() const override { return "gl_Position"; }

  // `layout(location = K) in vec3 brdf_Position;`, one line per attribute.
  std::string attributeDeclarations(const ShaderInterface &s) const;
  // `out vec3 brdf_vNormal;` (vertex stage) or `in ...` (fragment stage).
  std::string varyingDeclarations(const ShaderInterface &s, bool vertexStage) const;
  // `uniform TYPE NAME;` with the meaning in a comment where `commented`.
  std::string sceneUniform(SceneValue v, bool commented) const;
};

// One `uniform` line per parameter, its default as initialiser and its
// range in a comment. GLSL ES (`es`) has no uniform initialisers: the
// default is in the comment and the reflection, and the engine sets it.
std::string glslParameterUniforms(const ShaderInterface &s, bool es);
// GLSL's literals: `vec3(0.8, 0.3, 0.2)`, `1.0`.
const ValueSpelling &glslValueSpelling();
// A parameter's default as a GLSL literal: `0.5`, `vec3(0.8, 0.3, 0.2)`.
std::string glslDefaultValue(const Parameter &p);

} // namespace brdf

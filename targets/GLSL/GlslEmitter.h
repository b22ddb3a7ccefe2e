// GLSL's spelling of the shared C-like printer: what differs from the
// other targets is only here (types, reserved words, inf/NaN literals).
// The BRDF Explorer target prints its GLSL with this too, and the three.js
// target its GLSL ES.
#pragma once
#include "CLikeEmitter.h"
#include <string_view>

namespace brdf {

// GLSL's spelling of the call-like operations (GlslOperations.def).
const OperationTable &glslOperations();

// Whether `name` is one of the GLSL type names reserved as a family
// (its vector, matrix, buffer, texture and sampler types).
bool isGlslTypeFamilyName(std::string_view name);

class GlslEmitter : public CLikeEmitter {
public:
  GlslEmitter() : CLikeEmitter(glslOperations()) {}

protected:
  std::string typeName(Type t) const override { return t == Type::Float ? "float" : "vec3"; }
  bool isReserved(const std::string &name) const override;
  std::string floatLiteral(double value) const override;
  bool conditionalEvaluatesOneSide() const override { return true; }
};

// A parameter's default as a GLSL literal: `0.5`, `vec3(0.8, 0.3, 0.2)`.
std::string glslDefaultValue(const Parameter &p);
// One `uniform` line per parameter (`names` as assignParamNames gave them),
// its default as initialiser and its range in a comment. GLSL ES (`es`)
// has no uniform initialisers: the default is in the comment and the
// reflection, and the engine sets it. The GLSL and three.js targets share it.
std::string glslParameterUniforms(const Function &f, const std::vector<std::string> &names, bool es);

} // namespace brdf

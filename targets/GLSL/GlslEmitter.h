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

} // namespace brdf

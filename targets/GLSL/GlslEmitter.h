// GLSL's spelling of the shared C-like printer: what differs from the
// other targets is only here (types, reserved words, inf/NaN literals).
// The BRDF Explorer target prints its GLSL with this too.
#pragma once
#include "CLikeEmitter.h"

namespace brdf {

class GlslEmitter : public CLikeEmitter {
public:
  GlslEmitter() : CLikeEmitter(TargetSyntax::GLSL) {}

protected:
  std::string typeName(Type t) const override { return t == Type::Float ? "float" : "vec3"; }
  bool isReserved(const std::string &name) const override;
  std::string floatLiteral(double value) const override;
};

} // namespace brdf

// HLSL's spelling of the shared C-like printer: types, reserved words,
// inf/NaN literals and splats. The HLSL target and the engine targets
// built on HLSL (Unity, Unreal) print with it.
#pragma once
#include "CLikeEmitter.h"
#include <string_view>

namespace brdf {

// HLSL's spelling of the call-like operations (HlslOperations.def).
const OperationTable &hlslOperations();

// Whether `name` is one of the HLSL type names reserved as a family
// (its vector, matrix, buffer, texture and sampler types).
bool isHlslTypeFamilyName(std::string_view name);

class HlslEmitter : public CLikeEmitter {
public:
  HlslEmitter() : CLikeEmitter(hlslOperations()) {}

protected:
  std::string typeName(Type t) const override { return t == Type::Float ? "float" : "float3"; }
  bool isReserved(const std::string &name) const override;
  std::string floatLiteral(double value) const override;
  std::string splat(const std::string &scalar) const override;
};

} // namespace brdf

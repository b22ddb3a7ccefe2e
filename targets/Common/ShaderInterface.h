// What a shader pair must pass from vertex to fragment stage for one BRDF:
// derived from the builtins the IR reads, so the vertex stage computes
// only what the fragment stage uses.
#pragma once
#include "brdf/Function.h"

namespace brdf {

struct ShaderInterface {
  bool position = false; // world position, for I (toward the light) and O (toward the eye)
  bool normal = false;
  bool tangentFrame = false; // T and B
  bool usesLightDirection = false;
  bool usesViewDirection = false;

  static ShaderInterface forFunction(const Function &f);
};

} // namespace brdf

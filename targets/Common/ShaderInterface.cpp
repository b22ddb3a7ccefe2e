#include "ShaderInterface.h"

namespace brdf {

ShaderInterface ShaderInterface::forFunction(const Function &f) {
  ShaderInterface s;
  for (Builtin b : f.usedBuiltins()) {
    switch (b) {
    case Builtin::I: s.usesLightDirection = true; break;
    case Builtin::O: s.usesViewDirection = true; break;
    case Builtin::N: s.normal = true; break;
    case Builtin::H: s.usesLightDirection = s.usesViewDirection = true; break;
    case Builtin::R: s.usesLightDirection = s.normal = true; break;
    case Builtin::T:
    case Builtin::B: s.tangentFrame = true; break;
    }
  }
  // Without @cosine the shader multiplies f_r by max(0, N.I) itself.
  if (!f.cosineIncluded)
    s.usesLightDirection = s.normal = true;
  s.position = s.usesLightDirection || s.usesViewDirection;
  return s;
}

} // namespace brdf

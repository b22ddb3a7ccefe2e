#include "ShaderInterface.h"
#include "CLikeEmitter.h"
#include <algorithm>

namespace brdf {

ShaderBody shaderBody(const Function &f, const ShaderInputNames &n, const std::string &entry) {
  ShaderInterface s = ShaderInterface::forFunction(f);
  std::vector<Builtin> used = f.usedBuiltins();
  auto uses = [&](Builtin b) { return std::find(used.begin(), used.end(), b) != used.end(); };
  const std::string &v = n.vec3Type;
  ShaderBody body;
  std::string &out = body.statements;
  if (s.normal)
    out += "  " + v + " N = normalize(" + n.normal + ");\n";
  if (s.usesLightDirection)
    out += "  " + v + " I = normalize(brdf_LightPosition - " + n.position + ");\n";
  if (s.usesViewDirection)
    out += "  " + v + " O = normalize(brdf_CameraPosition - " + n.position + ");\n";
  if (uses(Builtin::H))
    out += "  " + v + " H = normalize(I + O);\n";
  if (uses(Builtin::R))
    out += "  " + v + " R = reflect(-I, N);\n";
  if (uses(Builtin::T))
    out += "  " + v + " T = normalize(" + n.tangent + ");\n";
  if (uses(Builtin::B))
    out += "  " + v + " B = normalize(" + n.bitangent + ");\n";
  out += "  " + v + " value = " + entry + "(" + CLikeEmitter::builtinArguments(f) + ");\n";
  if (f.cosineIncluded) {
    out += "  // @cosine: the formula already holds the cosine factor.\n";
    body.radiance = "value * brdf_LightIntensity";
  } else {
    body.radiance = "value * max(dot(N, I), 0.0) * brdf_LightIntensity";
  }
  return body;
}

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

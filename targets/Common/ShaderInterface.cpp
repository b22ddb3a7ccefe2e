#include "ShaderInterface.h"
#include "CLikeEmitter.h"

namespace brdf {

ShaderBody shaderBody(const Function &f, const ShaderInputNames &n, const std::string &entry,
                      const std::string &parameters) {
  ShaderInterface s = ShaderInterface::forFunction(f);
  const std::string &v = n.declaration;
  ShaderBody body;
  std::string &out = body.statements;
  if (s.normal)
    out += "  " + v + " N = normalize(" + n.normal + ");\n";
  auto toward = [&](const std::string &direction, const std::string &point) {
    return "normalize(" + (direction.empty() ? point + " - " + n.position : direction) + ")";
  };
  if (s.usesLightDirection)
    out += "  " + v + " I = " + toward(n.lightDirection, n.lightPosition) + ";\n";
  if (s.usesViewDirection)
    out += "  " + v + " O = " + toward(n.viewDirection, n.cameraPosition) + ";\n";
  if (s.tangentFrame) {
    // The interpolated tangent is no longer orthogonal to the interpolated
    // normal: Gram-Schmidt against N, and B from N x T with the
    // bitangent's sign, as brdf-render's CPU backend builds the frame (a
    // strongly anisotropic BRDF showed the triangles otherwise).
    out += "  " + v + " T = normalize(" + n.tangent + " - N * dot(N, " + n.tangent + "));\n";
    out += "  " + v + " B = cross(N, T) * (step(0.0, dot(cross(N, T), " + n.bitangent + ")) * 2.0 - 1.0);\n";
  }
  out += "  " + v + " value = " + entry + "(" + CLikeEmitter::builtinArguments(f) +
         (parameters.empty() ? "" : ", " + parameters) + ");\n";
  if (f.cosineIncluded) {
    out += "  // @cosine: the formula already holds the cosine factor.\n";
    body.radiance = "value * " + n.lightIntensity;
  } else {
    body.radiance = "value * max(dot(N, I), 0.0) * " + n.lightIntensity;
  }
  return body;
}

ShaderInterface ShaderInterface::forFunction(const Function &f) {
  ShaderInterface s;
  s.position = s.normal = s.usesLightDirection = s.usesViewDirection = true;
  s.tangentFrame = f.tangentFrame;
  return s;
}

} // namespace brdf

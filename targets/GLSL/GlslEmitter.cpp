#include "GlslEmitter.h"
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include <cmath>
#include <set>

namespace brdf {

const OperationTable &glslOperations() {
  static const OperationSpelling rows[] = {
#include "GlslOperations.def"
  };
  static const OperationTable table(rows);
  return table;
}

bool GlslEmitter::isReserved(const std::string &name) const {
  static const std::set<std::string> words = {
      "attribute", "const", "uniform", "varying", "layout", "centroid", "flat", "smooth", "noperspective",
      "patch", "sample", "break", "continue", "do", "for", "while", "switch", "case", "default", "if", "else",
      "subroutine", "in", "out", "inout", "float", "double", "int", "void", "bool", "true", "false",
      "invariant", "precise", "discard", "return", "mat2", "mat3", "mat4", "dmat2", "dmat3", "dmat4",
      "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "bvec2", "bvec3", "bvec4", "dvec2", "dvec3",
      "dvec4", "uint", "uvec2", "uvec3", "uvec4", "lowp", "mediump", "highp", "precision", "struct",
      "common", "partition", "active", "asm", "class", "union", "enum", "typedef", "template", "this",
      "resource", "goto", "inline", "noinline", "public", "static", "extern", "external", "interface",
      "long", "short", "half", "fixed", "unsigned", "superp", "input", "output", "hvec2", "hvec3",
      "hvec4", "fvec2", "fvec3", "fvec4", "filter", "sizeof", "cast", "namespace", "using", "main",
      "texture", "buffer", "shared", "coherent", "volatile", "restrict", "readonly", "writeonly",
      "atomic_uint", "sampler2D", "sampler3D", "samplerCube", "distance", "refract", "faceforward",
      "radians", "degrees", "sinh", "cosh", "tanh", "mod", "modf", "trunc", "round", "isnan", "isinf",
      "I", "O", "N", "H", "R", "T", "B"};
  return words.count(name) != 0;
}

std::string GlslEmitter::floatLiteral(double value) const {
  // GLSL has no literal for infinity or NaN; their bit patterns do.
  if (std::isinf(value))
    return std::string(value < 0 ? "-" : "") + "uintBitsToFloat(0x7F800000u)";
  if (std::isnan(value))
    return "uintBitsToFloat(0x7FC00000u)";
  return CLikeEmitter::floatLiteral(value);
}

std::string glslDefaultValue(const Parameter &p) {
  return p.kind == ParamKind::Color ? "vec3(" + formatFloatLiteral(p.defaultValue[0]) + ", " +
                                          formatFloatLiteral(p.defaultValue[1]) + ", " +
                                          formatFloatLiteral(p.defaultValue[2]) + ")"
                                    : formatFloatLiteral(p.defaultValue[0]);
}

std::string glslParameterUniforms(const Function &f, const std::vector<std::string> &names, bool es) {
  std::string out;
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    std::string value = glslDefaultValue(p);
    std::string comment = describeParameter(p, names[i]);
    if (es)
      comment = "default " + value + (comment.empty() ? "" : ", ") + comment;
    out += "uniform " + std::string(p.type() == Type::Vec3 ? "vec3 " : "float ") + names[i] +
           (es ? "" : " = " + value) + ";" + (comment.empty() ? "" : "  // " + comment) + "\n";
  }
  return out;
}

} // namespace brdf

#include "GlslEmitter.h"
#include "TargetSupport.h"
#include "TypeNameFamily.h"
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
      "I", "O", "N", "H", "R", "T", "B",
      // The rest of what glslang rejects as a uniform's or a local's name
      // (found by trying every identifier in its own tables; the families
      // below cover the vector, matrix, sampler and image types).
      "absoluteDifference", "acosh", "addSaturate", "all", "any", "asinh", "atanh", "average", "averageRounded",
      "beginInvocationInterlockARB", "controlBarrier", "countLeadingZeros", "countTrailingZeros", "dFdx", "dFdy",
      "debugPrintfEXT", "determinant", "devicecoherent", "endInvocationInterlockARB", "equal", "floatBitsToInt",
      "floatBitsToUint", "fwidth", "greaterThan", "greaterThanEqual", "helperInvocationEXT", "intBitsToFloat",
      "inverse", "lessThan", "lessThanEqual", "matrixCompMult", "memoryBarrier", "multiply32x16", "nonprivate",
      "not", "notEqual", "outerProduct", "packHalf2x16", "packSnorm2x16", "packUnorm2x16", "queuefamilycoherent",
      "roundEven", "shadercallcoherent", "shadow2DEXT", "shadow2DProjEXT", "subgroupcoherent", "subtractSaturate",
      "texelFetch", "texelFetchOffset", "transpose", "uintBitsToFloat", "unpackHalf2x16", "unpackSnorm2x16",
      "unpackUnorm2x16", "workgroupcoherent"};
  return words.count(name) != 0 || isGlslTypeFamilyName(name);
}

// vec2 ... f64vec4, mat2 ... dmat4x4, sampler*, isampler*, image*,
// texture* (the type names of Vulkan GLSL, the built-in functions of every
// other). As a pattern: (|[biudfh]|[iu](8|16|32|64)|f(16|32|64))vec[2-4] |
// (|d|f(16|32|64))mat[2-4](x[2-4])? | [iu]?(sampler|image|texture)[0-9A-Z].*
bool isGlslTypeFamilyName(std::string_view name) {
  using enum TypeNameShape;
  return matchesTypeNameFamily(name, {"", "b", "i", "u", "d", "f", "h", "i8", "i16", "i32", "i64", "u8", "u16", "u32",
                                      "u64", "f16", "f32", "f64"},
                               "vec", Size2To4) ||
         matchesTypeNameFamily(name, {"", "d", "f16", "f32", "f64"}, "mat", Size2To4Matrix) ||
         matchesTypeNameFamily(name, {"", "i", "u"}, "sampler", UpperOrDigitThenAnything) ||
         matchesTypeNameFamily(name, {"", "i", "u"}, "image", UpperOrDigitThenAnything) ||
         matchesTypeNameFamily(name, {"", "i", "u"}, "texture", UpperOrDigitThenAnything);
}

std::string GlslEmitter::floatLiteral(double value) const {
  // GLSL has no literal for infinity or NaN; their bit patterns do.
  if (std::isinf(value))
    return std::string(value < 0 ? "-" : "") + "uintBitsToFloat(0x7F800000u)";
  if (std::isnan(value))
    return "uintBitsToFloat(0x7FC00000u)";
  return CLikeEmitter::floatLiteral(value);
}

} // namespace brdf

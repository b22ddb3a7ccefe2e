#include "HlslEmitter.h"
#include "TypeNameFamily.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace brdf {

const OperationTable &hlslOperations() {
  static const OperationSpelling rows[] = {
#include "HlslOperations.def"
  };
  static const OperationTable table(rows);
  return table;
}

bool HlslEmitter::isReserved(const std::string &name) const {
  static const std::set<std::string> words = {
      "asm", "bool", "break", "Buffer", "case", "cbuffer", "centroid", "class", "column_major", "compile",
      "const", "continue", "default", "discard", "do", "double", "dword", "else", "export", "extern", "false",
      "float", "float2", "float3", "float4", "float3x3", "float4x4", "for", "groupshared", "half", "if", "in",
      "inline", "inout", "int", "interface", "line", "lineadj", "linear", "matrix", "min16float", "namespace",
      "nointerpolation", "noperspective", "NULL", "out", "packoffset", "pass", "point", "precise", "register",
      "return", "row_major", "sample", "sampler", "SamplerState", "shared", "snorm", "static", "string",
      "struct", "switch", "tbuffer", "technique", "texture", "Texture2D", "triangle", "triangleadj", "true",
      "typedef", "uint", "uniform", "unorm", "unsigned", "vector", "void", "volatile", "while", "main",
      "lerp", "frac", "rsqrt", "saturate", "mul", "asfloat", "fmod", "clip", "ddx", "ddy", "input", "output",
      "I", "O", "N", "H", "R", "T", "B",
      // The rest of what glslang's HLSL front end rejects as a constant
      // buffer member's or a local's name (found by trying every identifier
      // in its tables), C++'s words among them; the families below cover
      // the vector, matrix, buffer, texture and sampler types.
      "InputPatch", "LineStream", "OutputPatch", "PointStream", "SamplerComparisonState", "SubpassInput",
      "SubpassInputMS", "TriangleStream", "auto", "catch", "char", "const_cast", "enum", "explicit", "friend",
      "globallycoherent", "goto", "long", "min16uint", "mutable", "new", "operator", "private", "protected",
      "public", "reinterpret_cast", "short", "signed", "sizeof", "static_cast", "template", "throw", "try",
      "typename", "uint64_t", "union", "using", "virtual", "layout", "ConstantBuffer", "this", "min10float",
      "min16int", "min12int", "string"};
  return words.count(name) != 0 || isHlslTypeFamilyName(name);
}

// As a pattern: (bool|int|uint|dword|half|float|double|min16float|
// min10float|min16int|min12int|min16uint)[1-4](x[1-4])? |
// (RW|Append|Consume)?(Structured|ByteAddress)?Buffer |
// (RW)?Texture[0-9A-Z].* | sampler[0-9A-Z_].*
bool isHlslTypeFamilyName(std::string_view name) {
  using enum TypeNameShape;
  if (matchesTypeNameFamily(name, {"bool", "int", "uint", "dword", "half", "float", "double", "min16float", "min10float",
                                   "min16int", "min12int", "min16uint"},
                            "", Size1To4Matrix))
    return true;
  for (std::string_view access : {"", "RW", "Append", "Consume"})
    if (name.substr(0, access.size()) == access &&
        matchesTypeNameFamily(name.substr(access.size()), {"", "Structured", "ByteAddress"}, "Buffer", Nothing))
      return true;
  return matchesTypeNameFamily(name, {"", "RW"}, "Texture", UpperOrDigitThenAnything) ||
         matchesTypeNameFamily(name, {""}, "sampler", UpperDigitOrUnderscoreThenAnything);
}

std::string HlslEmitter::floatLiteral(double value) const {
  if (std::isinf(value))
    return std::string(value < 0 ? "-" : "") + "asfloat(0x7F800000)";
  if (std::isnan(value))
    return "asfloat(0x7FC00000)";
  return CLikeEmitter::floatLiteral(value);
}

// HLSL has no one-argument float3(x): repeat a simple operand, cast the rest.
std::string HlslEmitter::splat(const std::string &scalar) const {
  bool simple = !scalar.empty() && std::all_of(scalar.begin(), scalar.end(), [](char c) {
    return std::isalnum((unsigned char)c) || c == '_' || c == '.';
  });
  return simple ? "float3(" + scalar + ", " + scalar + ", " + scalar + ")" : "((float3)(" + scalar + "))";
}

} // namespace brdf

#include "HlslEmitter.h"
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
      "I", "O", "N", "H", "R", "T", "B"};
  return words.count(name) != 0;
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

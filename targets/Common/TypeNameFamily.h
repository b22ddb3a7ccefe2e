// Families of type names a shading language reserves (vec3, f16mat2x4,
// isampler2D, RWTexture2D, min16float3x3): one of a few prefixes, a stem,
// and a shape after it. A plain matcher, not std::regex, whose pattern
// took half a millisecond to compile at every process start (a fifth of
// `brdf-emit -O2 --target=glsl` on a corpus file).
#pragma once
#include <initializer_list>
#include <string_view>

namespace brdf {

// What may follow the stem.
enum class TypeNameShape {
  Nothing,           // "Buffer"
  Size2To4,          // "vec3"
  Size2To4Matrix,    // "mat3", "mat2x4"
  Size1To4Matrix,    // "float3", "float4x4", "int1x2"
  UpperOrDigitThenAnything,           // "sampler2D...", "TextureCube..."
  UpperDigitOrUnderscoreThenAnything, // "sampler_x"
};

// Whether `name` is one of `prefixes` (which may include ""), then `stem`,
// then a rest of the `shape`.
bool matchesTypeNameFamily(std::string_view name, std::initializer_list<std::string_view> prefixes,
                           std::string_view stem, TypeNameShape shape);

} // namespace brdf

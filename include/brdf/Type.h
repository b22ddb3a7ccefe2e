// The two value types of the language and the IR.
#pragma once
#include <optional>
#include <string_view>

namespace brdf {

enum class Type : unsigned char { Float, Vec3 };

inline const char *typeName(Type t) { return t == Type::Float ? "float" : "vec3"; }

inline std::optional<Type> parseTypeName(std::string_view s) {
  if (s == "float")
    return Type::Float;
  if (s == "vec3")
    return Type::Vec3;
  return std::nullopt;
}

} // namespace brdf

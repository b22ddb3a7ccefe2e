// Reflection as data: a BRDF's parameters (with their names in one
// target's code, their doc comments, UI hints and buffer offsets), the
// builtin vectors it reads, its entry point. The same
// content as the target's --emit=reflection JSON, which it also keeps.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace brdfc {

// A parameter as the source declares it; a bool is a float 1 or 0 in code.
enum class ParamKind : unsigned char { Float, Color, Bool };

struct ParameterReflection {
  std::string name;    // as the source declares it
  std::string uniform; // its name in the target's code (uniform, member, ...)
  ParamKind kind = ParamKind::Float;
  std::array<double, 3> defaultValue{}; // [0] for a float or bool (1 or 0)
  std::optional<std::pair<double, double>> range;
  bool implicit = false; // used but never declared (paper compatibility)
  std::string doc;       // the source's doc comment, "" when there is none
  // What a material UI shows: "slider" (a float), "color", "checkbox" (a
  // bool, which the shader reads as a float 1 or 0).
  std::string widget;
  // A float whose range spans two decades or more (lo > 0, hi >= 100 lo)
  // wants a logarithmic slider, as brdf-studio's.
  bool logScale = false;
  // Bytes from the start of `Reflection::buffer`, where the target puts
  // the parameters in one (HLSL's constant buffer, GLSL's --params=ubo).
  std::optional<unsigned> offset;
};

// The uniform block or constant buffer that holds the parameters.
struct ParameterBufferReflection {
  std::string name;    // as the code declares it
  std::string layout;  // "std140" (GLSL) or "hlsl-cbuffer" (16-byte registers)
  std::string binding; // HLSL's register ("b0"); "" where the engine assigns it
  unsigned size = 0;   // bytes to allocate, a multiple of 16
};

struct Reflection {
  std::string name;     // the BRDF's name
  std::string target;   // the target whose names these are
  std::string function; // the entry point (function or namespace) in that target
  bool cosineIncluded = false;
  std::vector<ParameterReflection> parameters;
  std::optional<ParameterBufferReflection> buffer; // when the target declares one
  std::vector<std::string> builtins; // "I", "O", "N", ... in that order
  std::string json;                  // the target's reflection JSON text
};

} // namespace brdfc

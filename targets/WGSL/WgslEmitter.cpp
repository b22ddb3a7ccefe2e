#include "WgslEmitter.h"
#include <cmath>
#include <set>

namespace brdf {

const OperationTable &wgslOperations() {
  static const OperationSpelling rows[] = {
#include "WgslOperations.def"
  };
  static const OperationTable table(rows);
  return table;
}

bool WgslEmitter::isReserved(const std::string &name) const {
  // WGSL's keywords and reserved words (W3C WGSL, 15.2 and 15.3), the
  // predeclared types, the builtins the operation table calls (a local may
  // shadow a builtin in WGSL, and the call after it would then fail), and
  // the renderer interface's names.
  static const std::set<std::string> words = {
      "alias", "break", "case", "const", "const_assert", "continue", "continuing", "default", "diagnostic",
      "discard", "else", "enable", "false", "fn", "for", "if", "let", "loop", "override", "requires", "return",
      "struct", "switch", "true", "var", "while", "NULL", "Self", "abstract", "active", "alignas", "alignof", "as",
      "asm", "asm_fragment", "async", "attribute", "auto", "await", "become", "binding_array", "cast", "catch",
      "class", "co_await", "co_return", "co_yield", "coherent", "column_major", "common", "compile",
      "compile_fragment", "concept", "const_cast", "consteval", "constexpr", "constinit", "crate", "debugger",
      "decltype", "delete", "demote", "demote_to_helper", "do", "dynamic_cast", "enum", "explicit", "export",
      "extends", "extern", "external", "fallthrough", "filter", "final", "finally", "friend", "from", "fxgroup",
      "get", "goto", "groupshared", "highp", "impl", "implements", "import", "inline", "instanceof", "interface",
      "layout", "lowp", "macro", "macro_rules", "match", "mediump", "meta", "mod", "module", "move", "mut",
      "mutable", "namespace", "new", "nil", "noexcept", "noinline", "nointerpolation", "non_coherent",
      "noncoherent", "noperspective", "null", "nullptr", "of", "operator", "package", "packoffset", "partition",
      "pass", "patch", "pixelfragment", "precise", "precision", "premerge", "priv", "protected", "pub", "public",
      "readonly", "ref", "regardless", "register", "reinterpret_cast", "require", "resource", "restrict", "self",
      "set", "shared", "sizeof", "smooth", "snorm", "static", "static_assert", "static_cast", "std", "subroutine",
      "super", "target", "template", "this", "thread_local", "throw", "trait", "try", "type", "typedef", "typeid",
      "typename", "typeof", "union", "unless", "unorm", "unsafe", "unsized", "use", "using", "varying", "virtual",
      "volatile", "wgsl", "where", "with", "writeonly", "yield",
      "bool", "f16", "f32", "i32", "u32", "vec2", "vec3", "vec4", "mat2x2", "mat3x3", "mat4x4", "array", "atomic",
      "ptr", "sampler", "vec3f", "vec4f", "mat3x3f", "mat4x4f", "bitcast", "select", "pow", "min", "max", "sin",
      "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log", "exp2", "log2", "sqrt", "inverseSqrt", "abs",
      "floor", "ceil", "fract", "sign", "saturate", "clamp", "mix", "step", "smoothstep", "dot", "cross", "length",
      "normalize", "reflect", "in", "out", "main", "varyings", "vertex", "value", "world",
      "I", "O", "N", "H", "R", "T", "B"};
  return words.count(name) != 0;
}

std::string WgslEmitter::floatLiteral(double value) const {
  // WGSL has no infinity or NaN: a constant expression that makes one is a
  // shader-creation error. The target refuses such a BRDF before printing
  // (WgslTarget.cpp); this spelling is never emitted.
  if (!std::isfinite(value))
    return "<non-finite>";
  return CLikeEmitter::floatLiteral(value);
}

std::string WgslEmitter::declareLocal(Type t, const std::string &name, const std::string &value) const {
  return "let " + name + ": " + typeName(t) + " = " + value + ";";
}

std::string WgslEmitter::functionHeader(Type result, const std::string &name, const std::vector<Argument> &args) const {
  std::string list;
  for (const Argument &a : args)
    list += (list.empty() ? "" : ", ") + a.name + ": " + (a.typeSpelling.empty() ? typeName(a.type) : a.typeSpelling);
  return "fn " + name + "(" + list + ") -> " + typeName(result);
}

std::string WgslEmitter::structDeclaration(const std::string &type, const Function &f,
                                           const std::vector<std::string> &names,
                                           const std::vector<std::string> &comments) const {
  std::string out = "struct " + type + " {\n";
  for (size_t i = 0; i < f.params.size(); ++i)
    out += "  " + names.at(i) + ": " + typeName(f.params[i].type()) + "," +
           (i < comments.size() && !comments[i].empty() ? "  // " + comments[i] : "") + "\n";
  if (f.params.empty()) // WGSL has no empty struct
    out += "  unused: " + typeName(Type::Float) + ",\n";
  return out + "}\n";
}

std::string WgslEmitter::parameterStructDeclaration(const Function &f, const std::vector<std::string> &names) const {
  return structDeclaration(parameterStructType(), f, names, {});
}

} // namespace brdf

#include "GlslGlue.h"
#include <fmt/format.h>

namespace brdf {

std::string GlslGlue::attributeDeclarations(const ShaderInterface &s) const {
  std::string out;
  for (size_t k = 0; k < s.vertexInputs.size(); ++k) {
    VertexInput v = s.vertexInputs[k];
    out += fmt::format("layout(location = {}) in {} {};{}\n", k, typeName(shapeOf(v)), input(v),
                       v == VertexInput::Tangent ? " // xyz: tangent, w: bitangent sign" : "");
  }
  return out;
}

std::string GlslGlue::varyingDeclarations(const ShaderInterface &s, bool vertexStage) const {
  std::string out;
  for (Varying v : s.varyings)
    out += fmt::format("{} vec3 {};\n", vertexStage ? "out" : "in", vertexStage ? varyingOut(v) : varyingIn(v));
  return out;
}

std::string GlslGlue::sceneUniform(SceneValue v, bool commented) const {
  std::string declaration = fmt::format("uniform {} {};", typeName(shapeOf(v)), scene(v));
  if (!commented)
    return declaration + "\n";
  return withAlignedComment(declaration, scene(v), meaningOf(v)) + "\n";
}

const ValueSpelling &glslValueSpelling() {
  static const ValueSpelling spelling{"vec3(", ", ", ")", true};
  return spelling;
}

std::string glslDefaultValue(const Parameter &p) { return defaultValueText(p, glslValueSpelling()); }

std::string glslParameterUniforms(const ShaderInterface &s, bool es) {
  std::string out;
  for (const ParameterDeclaration &p : s.parameters) {
    std::string comment = parameterComment(p, {.defaultValue = es ? std::optional(glslValueSpelling()) : std::nullopt});
    out += fmt::format("uniform {} {}{};{}\n", p.type == Type::Vec3 ? "vec3" : "float", p.name,
                       es ? "" : " = " + glslDefaultValue(*p.source), comment.empty() ? "" : "  // " + comment);
  }
  return out;
}

} // namespace brdf

#include "ShaderGlue.h"
#include <algorithm>
#include <fmt/format.h>

namespace brdf {

namespace {
template <class T> bool has(const std::vector<T> &values, T v) {
  return std::find(values.begin(), values.end(), v) != values.end();
}
} // namespace

std::string ShaderGlue::typeName(InterfaceShape shape) const {
  switch (shape) {
  case InterfaceShape::Vec3:
    return types_.vec3;
  case InterfaceShape::Vec4:
    return types_.vec4;
  case InterfaceShape::Mat3:
    return types_.mat3;
  case InterfaceShape::Mat4:
    return types_.mat4;
  }
  return "";
}

std::string ShaderGlue::transform(const std::string &matrix, const std::string &vector) const {
  return matrix + " * " + vector;
}

std::string ShaderGlue::transformDirection(const std::string &matrix, const std::string &vector) const {
  return fmt::format("{}({}) * {}", typeName(InterfaceShape::Mat3), matrix, vector);
}

std::string ShaderGlue::vector4(const std::string &xyz, const std::string &w) const {
  return fmt::format("{}({}, {})", typeName(InterfaceShape::Vec4), xyz, w);
}

std::string ShaderGlue::localDeclaration(InterfaceShape shape, const std::string &name,
                                         const std::string &value) const {
  return fmt::format("{} {} = {};", typeName(shape), name, value);
}

std::string ShaderGlue::worldNormal() const {
  return fmt::format("normalize({})", transform(scene(SceneValue::NormalMatrix), input(VertexInput::Normal)));
}

std::string ShaderGlue::towardLight() const {
  return scene(SceneValue::LightPosition) + " - " + varyingIn(Varying::WorldPosition);
}

std::string ShaderGlue::towardEye() const {
  return scene(SceneValue::CameraPosition) + " - " + varyingIn(Varying::WorldPosition);
}

std::string ShaderGlue::vertexStatements(const ShaderInterface &s) const {
  std::string out;
  auto line = [&](const std::string &text) { out += "  " + text + "\n"; };
  auto assign = [&](Varying v, const std::string &value) { line(varyingOut(v) + " = " + value + ";"); };
  line(localDeclaration(InterfaceShape::Vec4, "world",
                        transform(scene(SceneValue::ModelMatrix), vector4(input(VertexInput::Position), "1.0"))));
  if (has(s.varyings, Varying::WorldPosition))
    assign(Varying::WorldPosition, "world.xyz");
  if (has(s.varyings, Varying::Normal)) {
    out += worldNormalComment();
    assign(Varying::Normal, worldNormal());
  }
  if (has(s.varyings, Varying::Tangent)) {
    std::string tangent = input(VertexInput::Tangent);
    assign(Varying::Tangent,
           fmt::format("normalize({})", transformDirection(scene(SceneValue::ModelMatrix), tangent + ".xyz")));
    assign(Varying::Bitangent, fmt::format("cross({}, {}) * {}.w", varyingOut(Varying::Normal),
                                           varyingOut(Varying::Tangent), tangent));
  }
  line(clipPosition() + " = " + transform(scene(SceneValue::ViewProjectionMatrix), "world") + ";");
  return out;
}

ShaderBody ShaderGlue::fragmentStatements(const ShaderInterface &s) const {
  ShaderBody body;
  std::string &out = body.statements;
  auto local = [&](const std::string &name, const std::string &value) {
    out += "  " + localDeclaration(InterfaceShape::Vec3, name, value) + "\n";
  };
  local("N", "normalize(" + varyingIn(Varying::Normal) + ")");
  local("I", "normalize(" + towardLight() + ")");
  local("O", "normalize(" + towardEye() + ")");
  if (s.tangentFrame) {
    // The interpolated tangent is no longer orthogonal to the interpolated
    // normal: Gram-Schmidt against N, and B from N x T with the
    // bitangent's sign, as brdf-render's CPU backend builds the frame (a
    // strongly anisotropic BRDF showed the triangles otherwise).
    std::string tangent = varyingIn(Varying::Tangent), bitangent = varyingIn(Varying::Bitangent);
    local("T", fmt::format("normalize({0} - N * dot(N, {0}))", tangent));
    local("B", fmt::format("cross(N, T) * (step(0.0, dot(cross(N, T), {})) * 2.0 - 1.0)", bitangent));
  }
  std::string arguments;
  for (Builtin b : s.entryBuiltins)
    arguments += (arguments.empty() ? "" : ", ") + std::string(1, builtinName(b));
  local("value", s.entry + "(" + arguments + (s.parameterArgument.empty() ? "" : ", " + s.parameterArgument) + ")");
  if (s.cosineIncluded) {
    out += "  // @cosine: the formula already holds the cosine factor.\n";
    body.radiance = "value * " + lightIntensity();
  } else {
    body.radiance = "value * max(dot(N, I), 0.0) * " + lightIntensity();
  }
  return body;
}

} // namespace brdf

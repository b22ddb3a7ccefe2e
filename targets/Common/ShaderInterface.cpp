#include "ShaderInterface.h"
#include "CLikeEmitter.h"
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include <cctype>
#include <fmt/format.h>

namespace brdf {

InterfaceShape shapeOf(VertexInput v) {
  // The tangent's w is the bitangent's sign (a mirrored UV layout flips it).
  return v == VertexInput::Tangent ? InterfaceShape::Vec4 : InterfaceShape::Vec3;
}

InterfaceShape shapeOf(SceneValue v) {
  switch (v) {
  case SceneValue::ModelMatrix:
  case SceneValue::ViewProjectionMatrix:
    return InterfaceShape::Mat4;
  case SceneValue::NormalMatrix:
    return InterfaceShape::Mat3;
  case SceneValue::LightPosition:
  case SceneValue::CameraPosition:
  case SceneValue::LightIntensity:
    return InterfaceShape::Vec3;
  }
  return InterfaceShape::Vec3;
}

const char *meaningOf(SceneValue v) {
  switch (v) {
  case SceneValue::ModelMatrix:
    return "object to world";
  case SceneValue::ViewProjectionMatrix:
    return "world to clip space";
  case SceneValue::NormalMatrix:
    return "the inverse transpose of the model matrix's 3x3";
  case SceneValue::LightPosition:
  case SceneValue::CameraPosition:
    return "world space";
  case SceneValue::LightIntensity:
    return "the light's intensity";
  }
  return "";
}

const char *nameOf(VertexInput v) {
  switch (v) {
  case VertexInput::Position:
    return "position";
  case VertexInput::Normal:
    return "normal";
  case VertexInput::Tangent:
    return "tangent";
  }
  return "";
}

const char *nameOf(Varying v) {
  switch (v) {
  case Varying::WorldPosition:
    return "worldPosition";
  case Varying::Normal:
    return "normal";
  case Varying::Tangent:
    return "tangent";
  case Varying::Bitangent:
    return "bitangent";
  }
  return "";
}

const char *nameOf(SceneValue v) {
  switch (v) {
  case SceneValue::ModelMatrix:
    return "modelMatrix";
  case SceneValue::ViewProjectionMatrix:
    return "viewProjectionMatrix";
  case SceneValue::NormalMatrix:
    return "normalMatrix";
  case SceneValue::LightPosition:
    return "lightPosition";
  case SceneValue::CameraPosition:
    return "cameraPosition";
  case SceneValue::LightIntensity:
    return "lightIntensity";
  }
  return "";
}

std::string capitalized(const std::string &camelCase) {
  std::string out = camelCase;
  if (!out.empty())
    out[0] = char(std::toupper(static_cast<unsigned char>(out[0])));
  return out;
}

std::string snakeCase(const std::string &camelCase) {
  std::string out;
  for (char c : camelCase)
    out += std::isupper(static_cast<unsigned char>(c)) ? std::string("_") + char(std::tolower(c)) : std::string(1, c);
  return out;
}

std::string sceneGlobalName(SceneValue v) { return "brdf_" + capitalized(nameOf(v)); }

std::string withAlignedComment(const std::string &declaration, const std::string &name, const std::string &comment) {
  // The longest scene name, brdf_CameraPosition, and its ';' take 20
  // columns, then two spaces.
  return fmt::format("{:<{}}// {}", declaration, declaration.size() - name.size() + 21, comment);
}

std::string defaultValueText(const Parameter &p, const ValueSpelling &s) {
  auto number = [&](unsigned k) {
    return s.floatLiterals ? formatFloatLiteral(p.defaultValue[k]) : formatShortest(p.defaultValue[k]);
  };
  if (p.kind != ParamKind::Color)
    return number(0);
  return s.open + number(0) + s.separator + number(1) + s.separator + number(2) + s.close;
}

std::string parameterComment(const ParameterDeclaration &p, CommentParts parts) {
  std::string out;
  auto add = [&](const std::string &part) { out += (out.empty() ? "" : ", ") + part; };
  if (parts.offset)
    add(fmt::format("offset {}", p.offset));
  if (parts.defaultValue)
    add("default " + defaultValueText(*p.source, *parts.defaultValue));
  if (!p.detail.empty())
    add(p.detail);
  return out;
}

ShaderInterface ShaderInterface::stagesOf(const Function &f) {
  ShaderInterface s;
  s.tangentFrame = f.tangentFrame;
  s.cosineIncluded = f.cosineIncluded;
  s.vertexInputs = {VertexInput::Position, VertexInput::Normal};
  s.varyings = {Varying::WorldPosition, Varying::Normal};
  if (f.tangentFrame) {
    s.vertexInputs.push_back(VertexInput::Tangent);
    s.varyings.insert(s.varyings.end(), {Varying::Tangent, Varying::Bitangent});
  }
  s.vertexScene = {SceneValue::ModelMatrix, SceneValue::ViewProjectionMatrix, SceneValue::NormalMatrix};
  s.fragmentScene = {SceneValue::LightPosition, SceneValue::CameraPosition, SceneValue::LightIntensity};
  s.entryBuiltins = CLikeEmitter::interfaceBuiltins(f);
  return s;
}

std::vector<std::string> ShaderInterface::parameterNames() const {
  std::vector<std::string> names;
  for (const ParameterDeclaration &p : parameters)
    names.push_back(p.name);
  return names;
}

ShaderInterface ShaderInterface::describe(const Function &f, const std::vector<std::string> &names,
                                          const std::string &entry, std::optional<ParameterBufferLayout> layout) {
  ShaderInterface s = stagesOf(f);
  s.entry = entry;
  s.bufferPlacement = std::move(layout);
  const ParameterBufferLayout *placement = s.bufferPlacement ? &*s.bufferPlacement : nullptr;
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Parameter &p = f.params[i];
    s.parameters.push_back({&p, names.at(i), p.type(), describeParameter(p, names.at(i)),
                            placement ? placement->offsets.at(i) : 0u});
  }
  return s;
}

} // namespace brdf

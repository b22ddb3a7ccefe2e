#include "brdf/GlslProgram.h"
#include "brdf/Target.h"
#include <nlohmann/json.hpp>

namespace brdf {
namespace {

Expected<std::string> emitGlsl(const Function &f, EmitKind kind, ShaderStage stage) {
  TargetOptions options;
  options.emit = kind;
  options.stage = stage;
  return createTarget("glsl")->emit(f, options);
}

} // namespace

Status emitGlslProgram(const Function &f, GlslProgramSources &out) {
  Expected<std::string> vertex = emitGlsl(f, EmitKind::Shader, ShaderStage::Vertex);
  if (!vertex)
    return forward(vertex);
  Expected<std::string> fragment = emitGlsl(f, EmitKind::Shader, ShaderStage::Fragment);
  if (!fragment)
    return forward(fragment);
  Expected<std::string> reflection = emitGlsl(f, EmitKind::Reflection, ShaderStage::Fragment);
  if (!reflection)
    return forward(reflection);
  out.vertex = std::move(*vertex);
  out.fragment = std::move(*fragment);
  out.uniforms.clear();
  out.kinds.clear();
  auto j = nlohmann::json::parse(*reflection);
  for (size_t i = 0; i < j["parameters"].size() && i < f.params.size(); ++i) {
    out.uniforms.push_back(j["parameters"][i]["uniform"]);
    out.kinds.push_back(f.params[i].kind);
  }
  return {};
}

} // namespace brdf

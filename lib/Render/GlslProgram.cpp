#include "brdf/GlslProgram.h"
#include "brdf/Target.h"
#include <nlohmann/json.hpp>

namespace brdf {
namespace {

std::string emitGlsl(const Function &f, EmitKind kind, ShaderStage stage, std::string &error) {
  TargetOptions options;
  options.emit = kind;
  options.stage = stage;
  return createTarget("glsl")->emit(f, options, error);
}

} // namespace

std::string emitGlslProgram(const Function &f, GlslProgramSources &out) {
  std::string error;
  out.vertex = emitGlsl(f, EmitKind::Shader, ShaderStage::Vertex, error);
  out.fragment = error.empty() ? emitGlsl(f, EmitKind::Shader, ShaderStage::Fragment, error) : "";
  std::string reflection = error.empty() ? emitGlsl(f, EmitKind::Reflection, ShaderStage::Fragment, error) : "";
  if (!error.empty())
    return error;
  out.uniforms.clear();
  out.kinds.clear();
  auto j = nlohmann::json::parse(reflection);
  for (size_t i = 0; i < j["parameters"].size() && i < f.params.size(); ++i) {
    out.uniforms.push_back(j["parameters"][i]["uniform"]);
    out.kinds.push_back(f.params[i].kind);
  }
  return "";
}

} // namespace brdf

#include "brdf/TargetOutputs.h"

namespace brdf {

std::vector<TargetOutput> targetOutputs(std::string_view target, const std::string &profile) {
  auto with = [&](EmitKind kind, ShaderStage stage) {
    TargetOptions o;
    o.emit = kind;
    o.stage = stage;
    o.profile = profile;
    return o;
  };
  std::string p = profile.empty() ? "" : "." + profile;
  if (target == "glsl")
    return {{p + ".frag", with(EmitKind::Shader, ShaderStage::Fragment)},
            {p + ".vert", with(EmitKind::Shader, ShaderStage::Vertex)}};
  if (target == "hlsl")
    return {{".ps.hlsl", with(EmitKind::Shader, ShaderStage::Fragment)},
            {".vs.hlsl", with(EmitKind::Shader, ShaderStage::Vertex)}};
  if (target == "cpp")
    return {{".h", with(EmitKind::Shader, ShaderStage::Fragment)}};
  // Unity: the Custom Function file. Unreal: the .ush include the node's
  // Include File Paths name, and the node's Code, to paste (docs/targets/unreal.md).
  if (target == "unity")
    return {{".hlsl", with(EmitKind::Shader, ShaderStage::Fragment)}};
  if (target == "unreal")
    return {{".ush", with(EmitKind::Function, ShaderStage::Fragment)},
            {".custom-node.hlsl", with(EmitKind::Shader, ShaderStage::Fragment)}};
  return {{"." + std::string(target), with(EmitKind::Shader, ShaderStage::Fragment)}};
}

} // namespace brdf

#include "ShaderValidation.h"
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <memory>
#include <mutex>

namespace brdf::test {

namespace {
void initializeOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::unique_ptr<glslang::TShader> compile(const std::string &source, ShaderLanguage language, ShaderKind kind,
                                          const std::string &entryPoint, ValidationResult &result) {
  initializeOnce();
  EShLanguage stage = kind == ShaderKind::Vertex ? EShLangVertex : EShLangFragment;
  auto shader = std::make_unique<glslang::TShader>(stage);
  const char *text = source.c_str();
  shader->setStrings(&text, 1);
  EShMessages messages = EShMsgDefault;
  if (language == ShaderLanguage::HLSL) {
    shader->setEnvInput(glslang::EShSourceHlsl, stage, glslang::EShClientOpenGL, 100);
    shader->setEntryPoint(entryPoint.c_str());
    messages = EShMessages(EShMsgReadHlsl);
  }
  result.ok = shader->parse(GetDefaultResources(), 100, false, messages);
  if (!result.ok)
    result.log = std::string(shader->getInfoLog()) + shader->getInfoDebugLog();
  return shader;
}
} // namespace

ValidationResult validateShader(const std::string &source, ShaderLanguage language, ShaderKind kind,
                                const std::string &entryPoint) {
  ValidationResult result;
  compile(source, language, kind, entryPoint, result);
  return result;
}

ValidationResult validateProgram(const std::string &vertex, const std::string &fragment) {
  ValidationResult result;
  auto vs = compile(vertex, ShaderLanguage::GLSL, ShaderKind::Vertex, "main", result);
  if (!result.ok) {
    result.log = "vertex shader: " + result.log;
    return result;
  }
  auto fs = compile(fragment, ShaderLanguage::GLSL, ShaderKind::Fragment, "main", result);
  if (!result.ok) {
    result.log = "fragment shader: " + result.log;
    return result;
  }
  glslang::TProgram program;
  program.addShader(vs.get());
  program.addShader(fs.get());
  result.ok = program.link(EShMsgDefault);
  if (!result.ok)
    result.log = std::string(program.getInfoLog()) + program.getInfoDebugLog();
  return result;
}

ValidationResult validateSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                               const std::string &entryPoint) {
  initializeOnce();
  ValidationResult result;
  EShLanguage stage = kind == ShaderKind::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(stage);
  const char *text = source.c_str();
  shader.setStrings(&text, 1);
  bool hlsl = language == ShaderLanguage::HLSL;
  EShMessages messages;
  spv_target_env environment;
  if (hlsl) {
    shader.setEnvInput(glslang::EShSourceHlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEntryPoint(entryPoint.c_str());
    messages = EShMessages(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules);
    environment = SPV_ENV_VULKAN_1_0;
  } else {
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL, 100);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    messages = EShMessages(EShMsgSpvRules);
    environment = SPV_ENV_OPENGL_4_5;
  }
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
  shader.setAutoMapLocations(true);
  shader.setAutoMapBindings(true);
  if (!shader.parse(GetDefaultResources(), 100, false, messages)) {
    result.log = std::string("compile: ") + shader.getInfoLog();
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages) || !program.mapIO()) {
    result.log = std::string("link: ") + program.getInfoLog();
    return result;
  }
  std::vector<unsigned> spirv;
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv);
  spvtools::SpirvTools tools(environment);
  std::string messagesText;
  tools.SetMessageConsumer([&](spv_message_level_t, const char *, const spv_position_t &, const char *m) {
    messagesText += std::string(m) + "\n";
  });
  result.ok = tools.Validate(spirv);
  if (!result.ok)
    result.log = "spirv-val: " + messagesText;
  return result;
}

} // namespace brdf::test

#include "ShaderValidation.h"
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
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

} // namespace brdf::test

#include "ShaderValidation.h"
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <algorithm>
#include <map>
#include <memory>
#include <set>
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

ValidationResult compileToSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                                const std::string &entryPoint, std::vector<unsigned> &spirv) {
  initializeOnce();
  ValidationResult result;
  EShLanguage stage = kind == ShaderKind::Vertex ? EShLangVertex : EShLangFragment;
  glslang::TShader shader(stage);
  const char *text = source.c_str();
  shader.setStrings(&text, 1);
  bool hlsl = language == ShaderLanguage::HLSL;
  EShMessages messages;
  if (hlsl) {
    shader.setEnvInput(glslang::EShSourceHlsl, stage, glslang::EShClientVulkan, 100);
    shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_0);
    shader.setEntryPoint(entryPoint.c_str());
    messages = EShMessages(EShMsgReadHlsl | EShMsgSpvRules | EShMsgVulkanRules);
  } else {
    shader.setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL, 100);
    shader.setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    messages = EShMessages(EShMsgSpvRules);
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
  glslang::GlslangToSpv(*program.getIntermediate(stage), spirv);
  result.ok = true;
  return result;
}

ValidationResult validateSpirv(const std::string &source, ShaderLanguage language, ShaderKind kind,
                               const std::string &entryPoint) {
  std::vector<unsigned> spirv;
  ValidationResult result = compileToSpirv(source, language, kind, entryPoint, spirv);
  if (!result.ok)
    return result;
  bool hlsl = language == ShaderLanguage::HLSL;
  spvtools::SpirvTools tools(hlsl ? SPV_ENV_VULKAN_1_0 : SPV_ENV_OPENGL_4_5);
  std::string messagesText;
  tools.SetMessageConsumer([&](spv_message_level_t, const char *, const spv_position_t &, const char *m) {
    messagesText += std::string(m) + "\n";
  });
  // HLSL's constant-buffer packing (a float3 at offset 4, after a float)
  // is SPIR-V's relaxed block layout: VK_KHR_relaxed_block_layout, core in
  // Vulkan 1.1, and what DXC's SPIR-V output needs as well.
  spvtools::ValidatorOptions options;
  options.SetRelaxBlockLayout(hlsl);
  result.ok = tools.Validate(spirv.data(), spirv.size(), options);
  if (!result.ok)
    result.log = "spirv-val: " + messagesText;
  return result;
}

namespace {
// The blocks of a SPIR-V module as its decorations lay them out: each
// struct decorated Block, its members' names and Offset decorations,
// nested structs flattened to "member.field" with their offsets added.
BlockReflection spirvBlocks(const std::vector<unsigned> &words) {
  std::map<unsigned, std::string> names;
  std::map<unsigned, std::map<unsigned, std::string>> memberNames;
  std::map<unsigned, std::map<unsigned, int>> memberOffsets;
  std::map<unsigned, std::vector<unsigned>> structs; // id -> member type ids
  std::map<unsigned, int> scalarSizes;               // float types: bytes
  std::map<unsigned, std::pair<unsigned, unsigned>> vectors; // id -> component type, count
  std::set<unsigned> blocks;
  auto text = [&](size_t at, size_t end) {
    std::string out;
    for (size_t w = at; w < end; ++w)
      for (int k = 0; k < 4; ++k) {
        char c = char((words[w] >> (8 * k)) & 0xFF);
        if (!c)
          return out;
        out += c;
      }
    return out;
  };
  // The instructions this needs (SPIR-V 1.0 opcodes and decorations).
  enum : unsigned { Name = 5, MemberName = 6, TypeFloat = 22, TypeVector = 23, TypeStruct = 30, Decorate = 71 };
  enum : unsigned { MemberDecorate = 72, DecorationBlock = 2, DecorationOffset = 35 };
  for (size_t at = 5; at < words.size();) {
    unsigned count = words[at] >> 16, op = words[at] & 0xFFFF;
    if (count == 0)
      break;
    const unsigned *w = &words[at];
    if (op == Name)
      names[w[1]] = text(at + 2, at + count);
    else if (op == MemberName)
      memberNames[w[1]][w[2]] = text(at + 3, at + count);
    else if (op == TypeFloat)
      scalarSizes[w[1]] = int(w[2] / 8);
    else if (op == TypeVector)
      vectors[w[1]] = {w[2], w[3]};
    else if (op == TypeStruct)
      structs[w[1]] = std::vector<unsigned>(w + 2, w + count);
    else if (op == Decorate && w[2] == DecorationBlock)
      blocks.insert(w[1]);
    else if (op == MemberDecorate && w[3] == DecorationOffset)
      memberOffsets[w[1]][w[2]] = int(w[4]);
    at += count;
  }
  auto sizeOf = [&](unsigned type) {
    if (auto v = vectors.find(type); v != vectors.end())
      return scalarSizes[v->second.first] * int(v->second.second);
    return scalarSizes.count(type) ? scalarSizes[type] : 0;
  };
  BlockReflection out;
  for (unsigned block : blocks) {
    int end = 0;
    auto flatten = [&](auto &self, unsigned type, const std::string &prefix, int base) -> void {
      for (unsigned i = 0; i < structs[type].size(); ++i) {
        unsigned member = structs[type][i];
        std::string name = prefix + memberNames[type][i];
        int offset = base + memberOffsets[type][i];
        if (structs.count(member)) {
          self(self, member, name + ".", offset);
        } else {
          out.members.push_back({name, names[block], offset});
          end = std::max(end, offset + sizeOf(member));
        }
      }
    };
    flatten(flatten, block, "", 0);
    out.blocks.push_back({names[block], end});
  }
  out.ok = true;
  return out;
}
} // namespace

BlockReflection reflectBlocks(const std::string &source, ShaderLanguage language, ShaderKind kind,
                              const std::string &entryPoint) {
  BlockReflection out;
  // glslang's reflection API (buildReflection) reports std140 offsets for
  // a cbuffer even under EShMsgHlslOffsets, unlike the Offset decorations
  // of the SPIR-V it writes, which are what a GPU reads: for HLSL, read
  // those.
  if (language == ShaderLanguage::HLSL) {
    std::vector<unsigned> spirv;
    ValidationResult compiled = compileToSpirv(source, language, kind, entryPoint, spirv);
    if (!compiled.ok) {
      out.log = compiled.log;
      return out;
    }
    return spirvBlocks(spirv);
  }
  ValidationResult result;
  auto shader = compile(source, language, kind, entryPoint, result);
  if (!result.ok) {
    out.log = result.log;
    return out;
  }
  glslang::TProgram program;
  program.addShader(shader.get());
  if (!program.link(EShMsgDefault) ||
      !program.buildReflection(EShReflectionDefault | EShReflectionAllBlockVariables)) {
    out.log = std::string("link: ") + program.getInfoLog();
    return out;
  }
  for (int i = 0; i < program.getNumUniformBlocks(); ++i)
    out.blocks.push_back({program.getUniformBlock(i).name, program.getUniformBlock(i).size});
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const glslang::TObjectReflection &u = program.getUniform(i);
    if (u.index >= 0) // in a block
      out.members.push_back({u.name, program.getUniformBlock(u.index).name, u.offset});
  }
  out.ok = true;
  return out;
}

} // namespace brdf::test

// GLSL backend: the seed paper's vertex + fragment shader pair, the bare
// BRDF function, and reflection JSON. Profiles: 330 (default) and 450 core,
// and es300 (GLSL ES 3.00: precision qualifiers, no uniform initialisers).
// The renderer-facing interface is fixed and documented in
// docs/targets/glsl.md, so one renderer drives any BRDF.
#include "GlslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "GlslGlue.h"
#include "TargetSupport.h"
#include "ShaderTarget.h"
#include <algorithm>

namespace brdf {
namespace {

struct Profile {
  std::string version;
  bool es = false;
};

class GlslTarget final : public ShaderTarget<GlslEmitter> {
public:
  std::string_view name() const override { return "glsl"; }
  bool supports(EmitKind kind) const override { return kind != EmitKind::Material; }
  // The profile, when given, names the pair so that two dialects can share a folder.
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    std::string p = profile.empty() ? "" : "." + profile;
    return {targetOutput(p + ".frag", EmitKind::Shader, ShaderStage::Fragment, profile),
            targetOutput(p + ".vert", EmitKind::Shader, ShaderStage::Vertex, profile)};
  }

protected:
  void reserveNames(GlslEmitter &emitter, const TargetOptions &options) const override {
    emitter.reserveName(blockName(options));
  }
  // The std140 offsets, which the reflection gives under --params=ubo.
  std::optional<BufferLayout> parameterBuffer(const TargetOptions &) const override { return BufferLayout::Std140; }

  Expected<std::string> print(const Function &f, ShaderInterface &interface, GlslEmitter &emitter,
                              const TargetOptions &options) const override {
    Profile profile;
    if (options.profile.empty() || options.profile == "330")
      profile.version = "#version 330 core";
    else if (options.profile == "450")
      profile.version = "#version 450 core";
    else if (options.profile == "es300")
      profile = {"#version 300 es", true};
    else {
      return failure("unknown GLSL profile '" + options.profile + "'; the profiles are 330 (the default), 450 and es300");
    }
    // Under --params=ubo the parameters keep their global names, as members
    // of one block without an instance name, so the function is unchanged.
    bool inBlock = options.parameters == ParameterPassing::UniformBlock && !f.params.empty();
    const std::string &entry = interface.entry;
    std::vector<std::string> names = interface.parameterNames();
    bool inStruct = emitter.parametersInStruct();
    ParameterBuffer buffer{blockName(options), BufferLayout::Std140, "", *interface.bufferPlacement};
    // Under --params=struct a whole shader holds the struct in one uniform.
    std::string uniforms = inStruct ? emitter.parameterStructDeclaration(f, names)
                           : inBlock ? uniformBlock(interface, buffer)
                                     : glslParameterUniforms(interface, profile.es);
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    switch (options.emit) {
    case EmitKind::Reflection: {
      auto j = reflect(f, "glsl", entry, names, emitter.parameterStructType(), inBlock ? &buffer : nullptr);
      j["interface"] = interfaceJson(interface);
      return jsonText(j);
    }
    case EmitKind::Function:
      return generatedHeader(f, inStruct  ? "the BRDF function and its parameter struct, to embed in a shader"
                                : inBlock ? "the BRDF function and its parameter uniform block, to embed in a shader"
                                          : "the BRDF function and its parameter uniforms, to embed in a shader") +
             "// Interface: docs/targets/glsl.md\n" + uniforms + "\n" + function;
    case EmitKind::Gradient:
      if (f.partials.empty())
        return failure(noPartialsToEmit());
      return generatedHeader(f, "the BRDF function with its derivatives, and its parameters, to embed in a shader") +
             "// Interface: docs/targets/glsl.md\n" + gradientComment(f) + uniforms + "\n" + function;
    case EmitKind::Material: // not written: Target::emit refuses it before generate()
    case EmitKind::Shader:
      break;
    }
    if (options.stage == ShaderStage::Vertex)
      return vertexShader(f, interface, profile);
    if (inStruct) {
      interface.parameterArgument = emitter.parameterStructInstance();
      uniforms += "uniform " + emitter.parameterStructType() + " " + interface.parameterArgument + ";\n";
    }
    return fragmentShader(f, interface, profile, uniforms, function);
  }

private:
  static std::string blockName(const TargetOptions &options) { return options.prefix + "BrdfParameters"; }
  static std::string precision(const Profile &profile) {
    return profile.es ? "precision highp float;\n" : "";
  }

  // --params=ubo: one std140 block (330 core, 450 core and ES 3.00 all
  // have it); its members have no initialisers, so each comment gives the
  // default, and its byte offset as the reflection does. No binding
  // qualifier (330 and ES 3.00 have none): the block binds to point 0
  // unless the engine calls glUniformBlockBinding.
  static std::string uniformBlock(const ShaderInterface &s, const ParameterBuffer &buffer) {
    std::string out = "layout(std140) uniform " + buffer.name + " {\n";
    for (const ParameterDeclaration &p : s.parameters)
      out += "  " + std::string(p.type == Type::Vec3 ? "vec3 " : "float ") + p.name + ";  // " +
             parameterComment(p, {.offset = true, .defaultValue = glslValueSpelling()}) + "\n";
    return out + "};\n";
  }

  static nlohmann::ordered_json interfaceJson(const ShaderInterface &s) {
    GlslGlue glue;
    nlohmann::ordered_json j;
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
    for (size_t k = 0; k < s.vertexInputs.size(); ++k)
      attributes.push_back({{"name", glue.input(s.vertexInputs[k])},
                            {"location", k},
                            {"type", glue.typeName(shapeOf(s.vertexInputs[k]))}});
    j["attributes"] = attributes;
    nlohmann::ordered_json uniforms = nlohmann::ordered_json::array();
    for (const auto *stage : {&s.vertexScene, &s.fragmentScene})
      for (SceneValue v : *stage)
        uniforms.push_back(glue.scene(v));
    j["uniforms"] = uniforms;
    j["output"] = "brdf_FragColor";
    return j;
  }

  static std::string vertexShader(const Function &f, const ShaderInterface &s, const Profile &profile) {
    GlslGlue glue;
    std::string out = profile.version + "\n" + generatedHeader(f, "vertex shader") +
                      "// Interface: docs/targets/glsl.md\n" + precision(profile) + "\n";
    out += glue.attributeDeclarations(s) + "\n";
    for (SceneValue v : s.vertexScene)
      out += glue.sceneUniform(v, /*commented=*/false);
    out += "\n" + glue.varyingDeclarations(s, /*vertexStage=*/true);
    return out + "\nvoid main() {\n" + glue.vertexStatements(s) + "}\n";
  }

  static std::string fragmentShader(const Function &f, const ShaderInterface &s, const Profile &profile,
                                    const std::string &uniforms, const std::string &function) {
    GlslGlue glue;
    std::string out = profile.version + "\n" + generatedHeader(f, "fragment shader") +
                      "// Interface: docs/targets/glsl.md\n" + precision(profile) + "\n";
    if (!uniforms.empty())
      out += "// Parameters\n" + uniforms + "\n";
    for (SceneValue v : s.fragmentScene) {
      if (v != SceneValue::LightIntensity)
        out += glue.sceneUniform(v, /*commented=*/true);
      else // the one scene value with a default, where GLSL allows it
        out += profile.es ? "uniform vec3 brdf_LightIntensity;  // set it: ES has no initialisers\n"
                          : "uniform vec3 brdf_LightIntensity = vec3(1.0);\n";
    }
    out += "\n" + glue.varyingDeclarations(s, /*vertexStage=*/false);
    out += "layout(location = 0) out vec4 brdf_FragColor;\n\n" + function + "\nvoid main() {\n";
    ShaderBody body = glue.fragmentStatements(s);
    return out + body.statements + "  brdf_FragColor = vec4(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createGlslTarget() { return std::make_unique<GlslTarget>(); }

} // namespace brdf

// GLSL backend: the seed paper's vertex + fragment shader pair, the bare
// BRDF function, and reflection JSON. Profiles: 330 (default) and 450 core,
// and es300 (GLSL ES 3.00: precision qualifiers, no uniform initialisers).
// The renderer-facing interface is fixed and documented in
// docs/targets/glsl.md, so one renderer drives any BRDF.
#include "GlslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "ShaderInterface.h"
#include "TargetSupport.h"
#include "brdf/Target.h"
#include <algorithm>

namespace brdf {
namespace {

struct Profile {
  std::string version;
  bool es = false;
};

class GlslTarget final : public Target {
public:
  std::string_view name() const override { return "glsl"; }
  const OperationTable &operations() const override { return glslOperations(); }
  // The profile, when given, names the pair so that two dialects can share a folder.
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    std::string p = profile.empty() ? "" : "." + profile;
    return {targetOutput(p + ".frag", EmitKind::Shader, ShaderStage::Fragment, profile),
            targetOutput(p + ".vert", EmitKind::Shader, ShaderStage::Vertex, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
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
    GlslEmitter emitter;
    emitter.configure(options);
    // Under --params=ubo the parameters keep their global names, as members
    // of one block without an instance name, so the function is unchanged.
    bool inBlock = options.parameters == ParameterPassing::UniformBlock && !f.params.empty();
    std::string block = options.prefix + "BrdfParameters";
    emitter.reserveName(block);
    std::vector<std::string> names = emitter.assignParamNames(f);
    std::string entry = emitter.entryName(f);
    bool inStruct = emitter.parametersInStruct();
    ParameterBuffer buffer{block, BufferLayout::Std140, "", layoutParameters(f, BufferLayout::Std140)};
    // Under --params=struct a whole shader holds the struct in one uniform.
    std::string uniforms = inStruct ? emitter.parameterStructDeclaration(f, names)
                           : inBlock ? uniformBlock(f, names, buffer)
                                     : glslParameterUniforms(f, names, profile.es);
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    switch (options.emit) {
    case EmitKind::Reflection: {
      auto j = reflect(f, "glsl", entry, names, emitter.parameterStructType(), inBlock ? &buffer : nullptr);
      j["interface"] = interfaceJson(f);
      return jsonText(j);
    }
    case EmitKind::Function:
      return generatedHeader(f, inStruct  ? "the BRDF function and its parameter struct, to embed in a shader"
                                : inBlock ? "the BRDF function and its parameter uniform block, to embed in a shader"
                                          : "the BRDF function and its parameter uniforms, to embed in a shader") +
             "// Interface: docs/targets/glsl.md\n" + uniforms + "\n" + function;
    case EmitKind::Material: // not written: Target::emit refuses it before generate()
    case EmitKind::Shader:
      break;
    }
    if (options.stage == ShaderStage::Vertex)
      return vertexShader(f, profile);
    std::string instance;
    if (inStruct) {
      instance = emitter.parameterStructInstance();
      uniforms += "uniform " + emitter.parameterStructType() + " " + instance + ";\n";
    }
    return fragmentShader(f, profile, uniforms, function, entry, instance);
  }

private:
  static std::string precision(const Profile &profile) {
    return profile.es ? "precision highp float;\n" : "";
  }

  // --params=ubo: one std140 block (330 core, 450 core and ES 3.00 all
  // have it); its members have no initialisers, so each comment gives the
  // default, and its byte offset as the reflection does. No binding
  // qualifier (330 and ES 3.00 have none): the block binds to point 0
  // unless the engine calls glUniformBlockBinding.
  static std::string uniformBlock(const Function &f, const std::vector<std::string> &names,
                                  const ParameterBuffer &buffer) {
    std::string out = "layout(std140) uniform " + buffer.name + " {\n";
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      std::string detail = describeParameter(p, names[i]);
      out += "  " + std::string(p.type() == Type::Vec3 ? "vec3 " : "float ") + names[i] + ";  // offset " +
             std::to_string(buffer.placement.offsets[i]) + ", default " + glslDefaultValue(p) +
             (detail.empty() ? "" : ", " + detail) + "\n";
    }
    return out + "};\n";
  }

  static nlohmann::ordered_json interfaceJson(const Function &f) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    nlohmann::ordered_json j;
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
    attributes.push_back({{"name", "brdf_Position"}, {"location", 0}, {"type", "vec3"}});
    if (s.normal || s.tangentFrame)
      attributes.push_back({{"name", "brdf_Normal"}, {"location", 1}, {"type", "vec3"}});
    if (s.tangentFrame)
      attributes.push_back({{"name", "brdf_Tangent"}, {"location", 2}, {"type", "vec4"}});
    j["attributes"] = attributes;
    nlohmann::ordered_json uniforms = nlohmann::ordered_json::array({"brdf_ModelMatrix", "brdf_ViewProjectionMatrix"});
    if (s.normal || s.tangentFrame)
      uniforms.push_back("brdf_NormalMatrix");
    if (s.usesLightDirection)
      uniforms.push_back("brdf_LightPosition");
    if (s.usesViewDirection)
      uniforms.push_back("brdf_CameraPosition");
    uniforms.push_back("brdf_LightIntensity");
    j["uniforms"] = uniforms;
    j["output"] = "brdf_FragColor";
    return j;
  }

  static std::string vertexShader(const Function &f, const Profile &profile) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    bool normal = s.normal || s.tangentFrame;
    std::string out = profile.version + "\n" + generatedHeader(f, "vertex shader") +
                      "// Interface: docs/targets/glsl.md\n" + precision(profile) + "\n";
    out += "layout(location = 0) in vec3 brdf_Position;\n";
    if (normal)
      out += "layout(location = 1) in vec3 brdf_Normal;\n";
    if (s.tangentFrame)
      out += "layout(location = 2) in vec4 brdf_Tangent; // xyz: tangent, w: bitangent sign\n";
    out += "\nuniform mat4 brdf_ModelMatrix;\nuniform mat4 brdf_ViewProjectionMatrix;\n";
    if (normal)
      out += "uniform mat3 brdf_NormalMatrix;\n";
    out += "\n";
    if (s.position)
      out += "out vec3 brdf_vWorldPosition;\n";
    if (s.normal)
      out += "out vec3 brdf_vNormal;\n";
    if (s.tangentFrame)
      out += "out vec3 brdf_vTangent;\nout vec3 brdf_vBitangent;\n";
    out += "\nvoid main() {\n  vec4 world = brdf_ModelMatrix * vec4(brdf_Position, 1.0);\n";
    if (s.position)
      out += "  brdf_vWorldPosition = world.xyz;\n";
    if (normal)
      out += std::string("  ") + (s.normal ? "brdf_vNormal" : "vec3 normal") +
             " = normalize(brdf_NormalMatrix * brdf_Normal);\n";
    if (s.tangentFrame) {
      std::string n = s.normal ? "brdf_vNormal" : "normal";
      out += "  brdf_vTangent = normalize(mat3(brdf_ModelMatrix) * brdf_Tangent.xyz);\n";
      out += "  brdf_vBitangent = cross(" + n + ", brdf_vTangent) * brdf_Tangent.w;\n";
    }
    out += "  gl_Position = brdf_ViewProjectionMatrix * world;\n}\n";
    return out;
  }

  static std::string fragmentShader(const Function &f, const Profile &profile, const std::string &uniforms,
                                    const std::string &function, const std::string &entry,
                                    const std::string &parameterStruct) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    std::string out = profile.version + "\n" + generatedHeader(f, "fragment shader") +
                      "// Interface: docs/targets/glsl.md\n" + precision(profile) + "\n";
    if (!uniforms.empty())
      out += "// Parameters\n" + uniforms + "\n";
    if (s.usesLightDirection)
      out += "uniform vec3 brdf_LightPosition;   // world space\n";
    if (s.usesViewDirection)
      out += "uniform vec3 brdf_CameraPosition;  // world space\n";
    out += profile.es ? "uniform vec3 brdf_LightIntensity;  // set it: ES has no initialisers\n\n"
                      : "uniform vec3 brdf_LightIntensity = vec3(1.0);\n\n";
    if (s.position)
      out += "in vec3 brdf_vWorldPosition;\n";
    if (s.normal)
      out += "in vec3 brdf_vNormal;\n";
    if (s.tangentFrame)
      out += "in vec3 brdf_vTangent;\nin vec3 brdf_vBitangent;\n";
    out += "layout(location = 0) out vec4 brdf_FragColor;\n\n" + function + "\nvoid main() {\n";
    ShaderBody body = shaderBody(f, {"vec3", "brdf_vWorldPosition", "brdf_vNormal", "brdf_vTangent", "brdf_vBitangent"},
                                 entry, parameterStruct);
    return out + body.statements + "  brdf_FragColor = vec4(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createGlslTarget() { return std::make_unique<GlslTarget>(); }

} // namespace brdf

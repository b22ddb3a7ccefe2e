// WGSL backend: one WebGPU shader module with a vertex entry point
// (brdf_vertex) and a fragment entry point (brdf_fragment), the parameters
// in a uniform buffer at @group(0) @binding(0) laid out by WGSL's rules
// (offsets in the reflection), the camera, light and transforms in a
// second one at @binding(1); the bare function; reflection. What WGSL
// spells differently is in WgslOperations.def and WgslEmitter.
// Interface: docs/targets/wgsl.md.
#include "WgslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "ShaderInterface.h"
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include "brdf/Target.h"
#include <cmath>

namespace brdf {
namespace {

// The scene buffer, the same for every BRDF, so one renderer drives any
// module: members in order with their WGSL types and offsets under the
// uniform address space's rules (a mat3x3<f32> is three columns 16 bytes
// apart, 48 bytes; a vec3<f32> aligns to 16).
struct SceneMember {
  const char *name, *type;
  unsigned offset;
  const char *meaning;
};
constexpr SceneMember kScene[] = {
    {"model_matrix", "mat4x4<f32>", 0, "object to world"},
    {"view_projection_matrix", "mat4x4<f32>", 64, "world to WebGPU clip space (z in [0, 1])"},
    {"normal_matrix", "mat3x3<f32>", 128, "the inverse transpose of the model matrix's 3x3"},
    {"light_position", "vec3<f32>", 176, "the point light, world space"},
    {"camera_position", "vec3<f32>", 192, "the eye, world space"},
    {"light_intensity", "vec3<f32>", 208, "the light's intensity"},
};
constexpr unsigned kSceneSize = 224;
constexpr const char *kParameterBinding = "@group(0) @binding(0)", *kSceneBinding = "@group(0) @binding(1)";

class WgslTarget final : public Target {
public:
  std::string_view name() const override { return "wgsl"; }
  const OperationTable &operations() const override { return wgslOperations(); }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    if (!options.profile.empty())
      return failure("the WGSL target has no profiles (its output is WGSL for WebGPU)");
    if (options.parameters == ParameterPassing::UniformBlock) {
      return failure("--params=ubo is GLSL's uniform block; WGSL's parameters already are one uniform buffer, "
                     "with its offsets in the reflection");
    }
    if (options.stage == ShaderStage::Vertex && options.emit == EmitKind::Shader)
      return failure("a WGSL module holds both stages (entry points brdf_vertex and brdf_fragment): drop --stage");
    if (std::string error = nonFiniteConstantError(f, "WGSL", "WGSL"); !error.empty())
      return failure(error);
    WgslEmitter emitter;
    emitter.configure(options);
    std::string prefix = emitter.globalPrefix();
    std::string structType = prefix + "BrdfParameters", instance = emitter.parameterStructInstance();
    emitter.reserveName(structType);
    emitter.reserveName(instance);
    std::vector<std::string> names = emitter.assignParamNames(f);
    bool inStruct = emitter.parametersInStruct();
    // The function reads the uniform buffer's members, or under
    // --params=struct its argument's (params.kd).
    if (!inStruct) {
      std::vector<std::string> references;
      for (const std::string &n : names)
        references.push_back(instance + "." + n);
      emitter.setParamReferences(references);
    }
    std::string entry = emitter.entryName(f);
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    bool hasBuffer = !f.params.empty() || inStruct;
    ParameterBuffer buffer{instance, BufferLayout::WgslUniform, kParameterBinding,
                           layoutParameters(f, BufferLayout::WgslUniform)};
    if (f.params.empty()) // the struct's one `unused` member
      buffer.placement.size = 4;
    // The function kind under --params=struct declares no buffer: the
    // engine binds the struct. The reflection describes the module.
    bool declaresBuffer = hasBuffer && !(inStruct && options.emit == EmitKind::Function);
    if (!declaresBuffer)
      buffer.binding.clear();
    std::string parameters = hasBuffer ? parameterDeclarations(f, emitter, structType, names, buffer, declaresBuffer)
                                       : "";
    switch (options.emit) {
    case EmitKind::Reflection: {
      auto j = reflect(f, "wgsl", entry, names, emitter.parameterStructType(), hasBuffer ? &buffer : nullptr);
      if (hasBuffer)
        j["parameter_buffer"]["struct"] = structType;
      j["interface"] = interfaceJson(f);
      return jsonText(j);
    }
    case EmitKind::Function:
      return generatedHeader(f, inStruct ? "the BRDF function and its parameter struct, to embed in a module"
                                         : "the BRDF function and its parameter uniform buffer, to embed in a module") +
             "// Interface: docs/targets/wgsl.md\n" + parameters + "\n" + function;
    case EmitKind::Material: // not written: Target::emit refuses it before generate()
    case EmitKind::Shader:
      break;
    }
    return shaderModule(f, parameters, function, entry, inStruct ? instance : "");
  }

private:
  // The parameter struct with each member's offset and default in a
  // comment (uniform buffers have no initialisers: the engine writes every
  // value), and the buffer's binding unless the engine binds the struct.
  static std::string parameterDeclarations(const Function &f, const WgslEmitter &emitter, const std::string &structType,
                                           const std::vector<std::string> &names, const ParameterBuffer &buffer,
                                           bool declareBinding) {
    std::vector<std::string> comments;
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      std::string value = p.kind == ParamKind::Color ? "(" + formatShortest(p.defaultValue[0]) + ", " +
                                                           formatShortest(p.defaultValue[1]) + ", " +
                                                           formatShortest(p.defaultValue[2]) + ")"
                                                     : formatShortest(p.defaultValue[0]);
      std::string detail = describeParameter(p, names[i]);
      comments.push_back("offset " + std::to_string(buffer.placement.offsets[i]) + ", default " + value +
                         (detail.empty() ? "" : ", " + detail));
    }
    std::string out = "\n// Parameters: one uniform buffer, WGSL's uniform layout (" +
                      std::to_string(buffer.placement.size) + " bytes; offsets as the reflection gives them).\n" +
                      emitter.structDeclaration(structType, f, names, comments);
    if (declareBinding)
      out += buffer.binding + " var<uniform> " + buffer.name + ": " + structType + ";\n";
    return out;
  }

  static nlohmann::ordered_json interfaceJson(const Function &f) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    nlohmann::ordered_json j;
    j["vertex_entry_point"] = "brdf_vertex";
    j["fragment_entry_point"] = "brdf_fragment";
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
    attributes.push_back({{"name", "position"}, {"location", 0}, {"format", "float32x3"}});
    attributes.push_back({{"name", "normal"}, {"location", 1}, {"format", "float32x3"}});
    if (s.tangentFrame)
      attributes.push_back({{"name", "tangent"}, {"location", 2}, {"format", "float32x4"}});
    j["attributes"] = attributes;
    nlohmann::ordered_json scene;
    scene["name"] = "brdf_scene";
    scene["struct"] = "BrdfScene";
    scene["binding"] = kSceneBinding;
    scene["size"] = kSceneSize;
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (const SceneMember &m : kScene)
      members.push_back({{"name", m.name}, {"type", m.type}, {"offset", m.offset}});
    scene["members"] = members;
    j["scene_buffer"] = scene;
    j["output"] = {{"location", 0}, {"type", "vec4<f32>"}};
    return j;
  }

  static std::string shaderModule(const Function &f, const std::string &parameters, const std::string &function,
                                  const std::string &entry, const std::string &parameterArgument) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    std::string out = generatedHeader(f, "WebGPU shader module, vertex entry point brdf_vertex, fragment entry point "
                                         "brdf_fragment") +
                      "// Interface: docs/targets/wgsl.md\n" + parameters;
    out += "\n// The scene: transforms, camera and light (" + std::to_string(kSceneSize) + " bytes).\nstruct BrdfScene {\n";
    for (const SceneMember &m : kScene)
      out += std::string("  ") + m.name + ": " + m.type + ",  // offset " + std::to_string(m.offset) + ", " + m.meaning +
             "\n";
    out += std::string("}\n") + kSceneBinding + " var<uniform> brdf_scene: BrdfScene;\n\n";
    out += "struct BrdfVertex {\n  @location(0) position: vec3<f32>,\n  @location(1) normal: vec3<f32>,\n";
    if (s.tangentFrame)
      out += "  @location(2) tangent: vec4<f32>,  // xyz: tangent, w: bitangent sign\n";
    out += "}\n\nstruct BrdfVaryings {\n  @builtin(position) clip_position: vec4<f32>,\n";
    if (s.position)
      out += "  @location(0) world_position: vec3<f32>,\n";
    if (s.normal)
      out += "  @location(1) normal: vec3<f32>,\n";
    if (s.tangentFrame)
      out += "  @location(2) tangent: vec3<f32>,\n  @location(3) bitangent: vec3<f32>,\n";
    out += "}\n\n@vertex\nfn brdf_vertex(v: BrdfVertex) -> BrdfVaryings {\n  var out: BrdfVaryings;\n";
    out += "  let world = brdf_scene.model_matrix * vec4<f32>(v.position, 1.0);\n";
    out += "  out.clip_position = brdf_scene.view_projection_matrix * world;\n";
    if (s.position)
      out += "  out.world_position = world.xyz;\n";
    std::string normal = s.normal ? "out.normal" : "normal";
    out += std::string("  ") + (s.normal ? "out.normal" : "let normal") +
           " = normalize(brdf_scene.normal_matrix * v.normal);\n";
    if (s.tangentFrame) {
      out += "  out.tangent = normalize((brdf_scene.model_matrix * vec4<f32>(v.tangent.xyz, 0.0)).xyz);\n";
      out += "  out.bitangent = cross(" + normal + ", out.tangent) * v.tangent.w;\n";
    }
    out += "  return out;\n}\n\n" + function + "\n";
    out += "@fragment\nfn brdf_fragment(varyings: BrdfVaryings) -> @location(0) vec4<f32> {\n";
    ShaderInputNames inputs{"let", "varyings.world_position", "varyings.normal", "varyings.tangent",
                            "varyings.bitangent"};
    inputs.lightPosition = "brdf_scene.light_position";
    inputs.cameraPosition = "brdf_scene.camera_position";
    inputs.lightIntensity = "brdf_scene.light_intensity";
    ShaderBody body = shaderBody(f, inputs, entry, parameterArgument);
    return out + body.statements + "  return vec4<f32>(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createWgslTarget() { return std::make_unique<WgslTarget>(); }

} // namespace brdf

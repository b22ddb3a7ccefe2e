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
#include "ShaderGlue.h"
#include <fmt/format.h>
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include "ShaderTarget.h"
#include <cmath>

namespace brdf {
namespace {

constexpr const char *kParameterBinding = "@group(0) @binding(0)", *kSceneBinding = "@group(0) @binding(1)";

// WGSL's names for the shared glue: the attributes and varyings are
// members of the vertex and varyings structs, and the scene is one uniform
// buffer, the same for every BRDF, so one renderer drives any module.
class WgslGlue final : public ShaderGlue {
public:
  WgslGlue() : ShaderGlue({"vec3<f32>", "vec4<f32>", "mat3x3<f32>", "mat4x4<f32>"}) {}
  std::string input(VertexInput v) const override { return "v." + member(v); }
  std::string varyingOut(Varying v) const override { return "out." + member(v); }
  std::string varyingIn(Varying v) const override { return "varyings." + member(v); }
  std::string scene(SceneValue v) const override { return "brdf_scene." + member(v); }
  std::string clipPosition() const override { return "out.clip_position"; }

  // WGSL's members are snake_case: world_position, model_matrix.
  template <class Value> static std::string member(Value v) { return snakeCase(nameOf(v)); }
  static const char *meaning(SceneValue v) {
    switch (v) {
    case SceneValue::ViewProjectionMatrix:
      return "world to WebGPU clip space (z in [0, 1])";
    case SceneValue::LightPosition:
      return "the point light, world space";
    case SceneValue::CameraPosition:
      return "the eye, world space";
    default:
      return meaningOf(v);
    }
  }

  // The scene buffer's members in order, under the uniform address
  // space's rules: every one of them (mat4x4, mat3x3 as three columns,
  // vec3) aligns to 16 bytes; a mat3x3<f32> takes 48.
  struct SceneMember {
    SceneValue value;
    unsigned offset;
  };
  static std::vector<SceneMember> sceneLayout(const ShaderInterface &s, unsigned *size) {
    std::vector<SceneMember> members;
    unsigned offset = 0;
    for (const auto *stage : {&s.vertexScene, &s.fragmentScene})
      for (SceneValue v : *stage) {
        members.push_back({v, offset});
        InterfaceShape shape = shapeOf(v);
        offset += shape == InterfaceShape::Mat4 ? 64 : shape == InterfaceShape::Mat3 ? 48 : 12;
        offset = (offset + 15) / 16 * 16;
      }
    *size = offset;
    return members;
  }

  std::string sceneDeclaration(const ShaderInterface &s) const {
    unsigned size = 0;
    std::vector<SceneMember> members = sceneLayout(s, &size);
    std::string out = fmt::format("\n// The scene: transforms, camera and light ({} bytes).\nstruct BrdfScene {{\n", size);
    for (const SceneMember &m : members)
      out += fmt::format("  {}: {},  // offset {}, {}\n", member(m.value), typeName(shapeOf(m.value)), m.offset,
                         meaning(m.value));
    return out + "}\n" + kSceneBinding + " var<uniform> brdf_scene: BrdfScene;\n";
  }
  std::string vertexStruct(const ShaderInterface &s) const {
    std::string out = "struct BrdfVertex {\n";
    for (size_t k = 0; k < s.vertexInputs.size(); ++k) {
      VertexInput v = s.vertexInputs[k];
      out += fmt::format("  @location({}) {}: {},{}\n", k, member(v), typeName(shapeOf(v)),
                         v == VertexInput::Tangent ? "  // xyz: tangent, w: bitangent sign" : "");
    }
    return out + "}\n";
  }
  std::string varyingsStruct(const ShaderInterface &s) const {
    std::string out = "struct BrdfVaryings {\n  @builtin(position) clip_position: vec4<f32>,\n";
    for (size_t k = 0; k < s.varyings.size(); ++k)
      out += fmt::format("  @location({}) {}: vec3<f32>,\n", k, member(s.varyings[k]));
    return out + "}\n";
  }

protected:
  // WGSL has no mat3x3(mat4x4) conversion: a direction is w = 0.
  std::string transformDirection(const std::string &matrix, const std::string &vector) const override {
    return "(" + matrix + " * " + vector4(vector, "0.0") + ").xyz";
  }
  std::string localDeclaration(InterfaceShape, const std::string &name, const std::string &value) const override {
    return "let " + name + " = " + value + ";";
  }
};

class WgslTarget final : public ShaderTarget<WgslEmitter> {
public:
  std::string_view name() const override { return "wgsl"; }

protected:
  void reserveNames(WgslEmitter &emitter, const TargetOptions &) const override {
    emitter.reserveName(emitter.globalPrefix() + "BrdfParameters");
    emitter.reserveName(emitter.parameterStructInstance());
  }
  std::optional<BufferLayout> parameterBuffer(const TargetOptions &) const override { return BufferLayout::WgslUniform; }

  Expected<std::string> print(const Function &f, ShaderInterface &interface, WgslEmitter &emitter,
                              const TargetOptions &options) const override {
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
    std::string structType = emitter.globalPrefix() + "BrdfParameters", instance = emitter.parameterStructInstance();
    std::vector<std::string> names = interface.parameterNames();
    const std::string &entry = interface.entry;
    bool inStruct = emitter.parametersInStruct();
    // The function reads the uniform buffer's members, or under
    // --params=struct its argument's (params.kd).
    if (!inStruct) {
      std::vector<std::string> references;
      for (const std::string &n : names)
        references.push_back(instance + "." + n);
      emitter.setParamReferences(references);
    }
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    bool hasBuffer = !f.params.empty() || inStruct;
    ParameterBuffer buffer{instance, BufferLayout::WgslUniform, kParameterBinding, *interface.bufferPlacement};
    if (f.params.empty()) // the struct's one `unused` member
      buffer.placement.size = 4;
    // The function kind under --params=struct declares no buffer: the
    // engine binds the struct. The reflection describes the module.
    bool declaresBuffer = hasBuffer && !(inStruct && options.emit == EmitKind::Function);
    if (!declaresBuffer)
      buffer.binding.clear();
    std::string parameters =
        hasBuffer ? parameterDeclarations(f, interface, emitter, structType, buffer, declaresBuffer) : "";
    switch (options.emit) {
    case EmitKind::Reflection: {
      auto j = reflect(f, "wgsl", entry, names, emitter.parameterStructType(), hasBuffer ? &buffer : nullptr);
      if (hasBuffer)
        j["parameter_buffer"]["struct"] = structType;
      j["interface"] = interfaceJson(interface);
      return jsonText(j);
    }
    case EmitKind::Function:
      return generatedHeader(f, inStruct ? "the BRDF function and its parameter struct, to embed in a module"
                                         : "the BRDF function and its parameter uniform buffer, to embed in a module") +
             "// Interface: docs/targets/wgsl.md\n" + parameters + "\n" + function;
    case EmitKind::Material: // not written: Target::emit refuses these before generate()
    case EmitKind::Gradient:
    case EmitKind::Shader:
      break;
    }
    if (inStruct)
      interface.parameterArgument = instance;
    return shaderModule(f, interface, parameters, function);
  }

private:
  // The parameter struct with each member's offset and default in a
  // comment (uniform buffers have no initialisers: the engine writes every
  // value), and the buffer's binding unless the engine binds the struct.
  static std::string parameterDeclarations(const Function &f, const ShaderInterface &s, const WgslEmitter &emitter,
                                           const std::string &structType, const ParameterBuffer &buffer,
                                           bool declareBinding) {
    std::vector<std::string> names, comments;
    for (const ParameterDeclaration &p : s.parameters) {
      names.push_back(p.name);
      comments.push_back(parameterComment(p, {.offset = true, .defaultValue = ValueSpelling{}}));
    }
    std::string out = fmt::format("\n// Parameters: one uniform buffer, WGSL's uniform layout ({} bytes; offsets as "
                                  "the reflection gives them).\n",
                                  buffer.placement.size) +
                      emitter.structDeclaration(structType, f, names, comments);
    if (declareBinding)
      out += buffer.binding + " var<uniform> " + buffer.name + ": " + structType + ";\n";
    return out;
  }

  static nlohmann::ordered_json interfaceJson(const ShaderInterface &s) {
    nlohmann::ordered_json j;
    j["vertex_entry_point"] = "brdf_vertex";
    j["fragment_entry_point"] = "brdf_fragment";
    nlohmann::ordered_json attributes = nlohmann::ordered_json::array();
    for (size_t k = 0; k < s.vertexInputs.size(); ++k) {
      VertexInput v = s.vertexInputs[k];
      attributes.push_back({{"name", WgslGlue::member(v)},
                            {"location", k},
                            {"format", shapeOf(v) == InterfaceShape::Vec4 ? "float32x4" : "float32x3"}});
    }
    j["attributes"] = attributes;
    WgslGlue glue;
    unsigned size = 0;
    nlohmann::ordered_json members = nlohmann::ordered_json::array();
    for (const WgslGlue::SceneMember &m : WgslGlue::sceneLayout(s, &size))
      members.push_back(
          {{"name", WgslGlue::member(m.value)}, {"type", glue.typeName(shapeOf(m.value))}, {"offset", m.offset}});
    nlohmann::ordered_json scene;
    scene["name"] = "brdf_scene";
    scene["struct"] = "BrdfScene";
    scene["binding"] = kSceneBinding;
    scene["size"] = size;
    scene["members"] = members;
    j["scene_buffer"] = scene;
    j["output"] = {{"location", 0}, {"type", "vec4<f32>"}};
    return j;
  }

  static std::string shaderModule(const Function &f, const ShaderInterface &s, const std::string &parameters,
                                  const std::string &function) {
    WgslGlue glue;
    std::string out = generatedHeader(f, "WebGPU shader module, vertex entry point brdf_vertex, fragment entry point "
                                         "brdf_fragment") +
                      "// Interface: docs/targets/wgsl.md\n" + parameters + glue.sceneDeclaration(s) + "\n" +
                      glue.vertexStruct(s) + "\n" + glue.varyingsStruct(s);
    out += "\n@vertex\nfn brdf_vertex(v: BrdfVertex) -> BrdfVaryings {\n  var out: BrdfVaryings;\n" +
           glue.vertexStatements(s) + "  return out;\n}\n\n" + function + "\n";
    out += "@fragment\nfn brdf_fragment(varyings: BrdfVaryings) -> @location(0) vec4<f32> {\n";
    ShaderBody body = glue.fragmentStatements(s);
    return out + body.statements + "  return vec4<f32>(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createWgslTarget() { return std::make_unique<WgslTarget>(); }

} // namespace brdf

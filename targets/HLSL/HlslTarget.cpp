// HLSL backend: a pixel shader with entry point `main` (and --stage=vertex
// its vertex shader), the parameters in a constant buffer, the bare
// function, and reflection. What differs from GLSL is in HlslOperations.def
// (lerp, frac, rsqrt, atan2, saturate), in HlslEmitter (float3, splats,
// asfloat for inf and NaN) and here (mul, semantics, constant buffers).
// Interface: docs/targets/hlsl.md.
#include "HlslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "ShaderGlue.h"
#include <cctype>
#include <fmt/format.h>
#include "TargetSupport.h"
#include "ShaderTarget.h"

namespace brdf {
namespace {

// HLSL's names for the shared glue: the attributes and varyings are
// members of the vertex and varyings structs, the scene values globals of
// two constant buffers, and a matrix product is mul().
class HlslGlue final : public ShaderGlue {
public:
  HlslGlue() : ShaderGlue({"float3", "float4", "float3x3", "float4x4"}) {}
  std::string input(VertexInput v) const override { return std::string("v.") + nameOf(v); }
  std::string varyingOut(Varying v) const override { return std::string("o.") + nameOf(v); }
  std::string varyingIn(Varying v) const override { return std::string("input.") + nameOf(v); }
  std::string scene(SceneValue v) const override { return sceneGlobalName(v); }
  std::string clipPosition() const override { return "o.position"; }

  // `cbuffer NAME : register(bK)` holding `values`, each commented with
  // its meaning where `commented` says so.
  std::string sceneBuffer(const std::string &name, unsigned slot, const std::vector<SceneValue> &values,
                          bool (*commented)(SceneValue)) const {
    std::string out = fmt::format("cbuffer {} : register(b{})\n{{\n", name, slot);
    for (SceneValue v : values) {
      std::string declaration = fmt::format("  {} {};", typeName(shapeOf(v)), scene(v));
      out += (commented(v) ? withAlignedComment(declaration, scene(v), meaningOf(v)) : declaration) + "\n";
    }
    return out + "};\n";
  }
  std::string vertexStruct(const ShaderInterface &s) const {
    std::string out = "struct BrdfVertex\n{\n";
    for (VertexInput v : s.vertexInputs) {
      // The semantic is the name in capitals: POSITION, NORMAL, TANGENT.
      std::string semantic = nameOf(v);
      for (char &c : semantic)
        c = char(std::toupper(static_cast<unsigned char>(c)));
      out += fmt::format("  {} {} : {};{}\n", typeName(shapeOf(v)), nameOf(v), semantic,
                         v == VertexInput::Tangent ? " // xyz: tangent, w: bitangent sign" : "");
    }
    return out + "};\n";
  }
  std::string varyingsStruct(const ShaderInterface &s) const {
    std::string out = "struct BrdfVaryings\n{\n  float4 position : SV_Position;\n";
    for (size_t k = 0; k < s.varyings.size(); ++k)
      out += fmt::format("  float3 {} : TEXCOORD{};\n", nameOf(s.varyings[k]), k);
    return out + "};\n";
  }

protected:
  std::string transform(const std::string &matrix, const std::string &vector) const override {
    return "mul(" + matrix + ", " + vector + ")";
  }
  std::string transformDirection(const std::string &matrix, const std::string &vector) const override {
    return "mul((float3x3)" + matrix + ", " + vector + ")";
  }
};

class HlslTarget final : public ShaderTarget<HlslEmitter> {
public:
  std::string_view name() const override { return "hlsl"; }
  bool supports(EmitKind kind) const override { return kind != EmitKind::Material; }
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".ps.hlsl", EmitKind::Shader, ShaderStage::Fragment, profile),
            targetOutput(".vs.hlsl", EmitKind::Shader, ShaderStage::Vertex, profile)};
  }

protected:
  std::optional<BufferLayout> parameterBuffer(const TargetOptions &) const override {
    return BufferLayout::HlslConstantBuffer;
  }

  Expected<std::string> print(const Function &f, ShaderInterface &interface, HlslEmitter &emitter,
                              const TargetOptions &options) const override {
    if (!options.profile.empty())
      return failure("the HLSL target has no profiles (its output is Shader Model 4+ HLSL)");
    if (options.parameters == ParameterPassing::UniformBlock) {
      return failure("--params=ubo is GLSL's uniform block; HLSL's parameters already are a constant buffer, "
                     "with its offsets in the reflection");
    }
    const std::string &entry = interface.entry;
    std::vector<std::string> names = interface.parameterNames();
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    bool inStruct = emitter.parametersInStruct();
    // The buffer a whole pixel shader declares: BrdfParameters, or under
    // --params=struct the buffer that holds the struct (which starts a
    // register, so its members' offsets are the same).
    std::string prefix = emitter.globalPrefix();
    ParameterBuffer buffer{prefix + (inStruct ? "BrdfParameterBuffer" : "BrdfParameters"),
                           BufferLayout::HlslConstantBuffer, inStruct || !prefix.empty() ? "" : "b0",
                           *interface.bufferPlacement};
    std::string parameters = inStruct ? "\n" + emitter.parameterStructDeclaration(f, names) + "\n"
                                      : parameterBuffer(interface, buffer);
    switch (options.emit) {
    case EmitKind::Reflection:
      return jsonText(reflect(f, "hlsl", entry, names, emitter.parameterStructType(),
                              f.params.empty() ? nullptr : &buffer));
    case EmitKind::Function:
      return generatedHeader(f, inStruct ? "the BRDF function and its parameter struct, to embed in a shader"
                                         : "the BRDF function and its parameter constant buffer, to embed in a shader") +
             "// Interface: docs/targets/hlsl.md\n" + parameters + function;
    case EmitKind::Gradient:
      if (f.partials.empty())
        return failure(noPartialsToEmit());
      return generatedHeader(f, "the BRDF function with its derivatives, and its parameters, to embed in a shader") +
             "// Interface: docs/targets/hlsl.md\n" + gradientComment(f) + parameters + function;
    case EmitKind::Material: // not written: Target::emit refuses it before generate()
    case EmitKind::Shader:
      break;
    }
    if (options.stage == ShaderStage::Vertex)
      return vertexShader(f, interface);
    if (inStruct) {
      interface.parameterArgument = emitter.parameterStructInstance();
      parameters += "cbuffer " + buffer.name + "\n{\n  " + emitter.parameterStructType() + " " +
                    interface.parameterArgument + ";\n};\n\n";
    }
    return pixelShader(f, interface, parameters, function);
  }

private:
  // Constant buffers hold no initialisers: the defaults are comments here
  // and values in the reflection JSON.
  // Under --prefix the buffer has no register of its own: several BRDFs
  // share the shader, and the engine binds each buffer.
  static std::string parameterBuffer(const ShaderInterface &s, const ParameterBuffer &buffer) {
    if (s.parameters.empty())
      return "\n";
    std::string out = "\ncbuffer " + buffer.name + (buffer.binding.empty() ? "" : " : register(" + buffer.binding + ")") +
                      "\n{\n";
    for (const ParameterDeclaration &p : s.parameters)
      out += "  " + std::string(p.type == Type::Vec3 ? "float3 " : "float ") + p.name + ";  // " +
             parameterComment(p, {.defaultValue = ValueSpelling{}}) + "\n";
    return out + "};\n\n";
  }

  static std::string vertexShader(const Function &f, const ShaderInterface &s) {
    HlslGlue glue;
    std::string out = generatedHeader(f, "vertex shader") + "// Interface: docs/targets/hlsl.md\n\n";
    out += glue.sceneBuffer("BrdfTransforms", 2, s.vertexScene, [](SceneValue) { return false; });
    out += "\n" + glue.vertexStruct(s) + "\n" + glue.varyingsStruct(s) + "\nBrdfVaryings main(BrdfVertex v)\n{\n";
    return out + "  BrdfVaryings o;\n" + glue.vertexStatements(s) + "  return o;\n}\n";
  }

  static std::string pixelShader(const Function &f, const ShaderInterface &s, const std::string &parameters,
                                 const std::string &function) {
    HlslGlue glue;
    std::string out = generatedHeader(f, "pixel shader") + "// Interface: docs/targets/hlsl.md\n" + parameters;
    out += glue.sceneBuffer("BrdfLight", 1, s.fragmentScene,
                            [](SceneValue v) { return v != SceneValue::LightIntensity; });
    out += "\n" + glue.varyingsStruct(s) + "\n" + function + "\n";
    out += "float4 main(BrdfVaryings input) : SV_Target\n{\n";
    ShaderBody body = glue.fragmentStatements(s);
    return out + body.statements + "  return float4(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createHlslTarget() { return std::make_unique<HlslTarget>(); }

} // namespace brdf

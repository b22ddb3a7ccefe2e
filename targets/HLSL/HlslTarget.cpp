// HLSL backend: a pixel shader with entry point `main` (and --stage=vertex
// its vertex shader), the parameters in a constant buffer, the bare
// function, and reflection. What differs from GLSL is in HlslOperations.def
// (lerp, frac, rsqrt, atan2, saturate), in HlslEmitter (float3, splats,
// asfloat for inf and NaN) and here (mul, semantics, constant buffers).
// Interface: docs/targets/hlsl.md.
#include "HlslEmitter.h"
#include "brdf/JsonText.h"
#include "Reflection.h"
#include "ShaderInterface.h"
#include "TargetSupport.h"
#include "brdf/NumberFormat.h"
#include "brdf/Target.h"

namespace brdf {
namespace {

class HlslTarget final : public Target {
public:
  std::string_view name() const override { return "hlsl"; }
  const OperationTable &operations() const override { return hlslOperations(); }
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".ps.hlsl", EmitKind::Shader, ShaderStage::Fragment, profile),
            targetOutput(".vs.hlsl", EmitKind::Shader, ShaderStage::Vertex, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    if (!options.profile.empty())
      return failure("the HLSL target has no profiles (its output is Shader Model 4+ HLSL)");
    if (options.parameters == ParameterPassing::UniformBlock) {
      return failure("--params=ubo is GLSL's uniform block; HLSL's parameters already are a constant buffer, "
                     "with its offsets in the reflection");
    }
    HlslEmitter emitter;
    emitter.configure(options);
    std::vector<std::string> names = emitter.assignParamNames(f);
    std::string entry = emitter.entryName(f);
    Expected<std::string> emitted = emitter.emitFunction(f, entry);
    if (!emitted)
      return forward(emitted);
    std::string function = std::move(*emitted);
    bool inStruct = emitter.parametersInStruct();
    std::string parameters = inStruct ? "\n" + emitter.parameterStructDeclaration(f, names) + "\n"
                                      : parameterBuffer(f, names, emitter.globalPrefix());
    switch (options.emit) {
    case EmitKind::Reflection: {
      // The buffer a whole pixel shader declares: BrdfParameters, or under
      // --params=struct the buffer that holds the struct (which starts a
      // register, so its members' offsets are the same).
      std::string prefix = emitter.globalPrefix();
      ParameterBuffer buffer{prefix + (inStruct ? "BrdfParameterBuffer" : "BrdfParameters"),
                             BufferLayout::HlslConstantBuffer, inStruct || !prefix.empty() ? "" : "b0",
                             layoutParameters(f, BufferLayout::HlslConstantBuffer)};
      return jsonText(reflect(f, "hlsl", entry, names, emitter.parameterStructType(),
                              f.params.empty() ? nullptr : &buffer));
    }
    case EmitKind::Function:
      return generatedHeader(f, inStruct ? "the BRDF function and its parameter struct, to embed in a shader"
                                         : "the BRDF function and its parameter constant buffer, to embed in a shader") +
             "// Interface: docs/targets/hlsl.md\n" + parameters + function;
    case EmitKind::Material: // not written: Target::emit refuses it before generate()
    case EmitKind::Shader:
      break;
    }
    if (options.stage == ShaderStage::Vertex)
      return vertexShader(f);
    std::string instance;
    if (inStruct) {
      instance = emitter.parameterStructInstance();
      parameters += "cbuffer " + emitter.globalPrefix() + "BrdfParameterBuffer\n{\n  " + emitter.parameterStructType() +
                    " " + instance + ";\n};\n\n";
    }
    return pixelShader(f, parameters, function, entry, instance);
  }

private:
  // Constant buffers hold no initialisers: the defaults are comments here
  // and values in the reflection JSON.
  // Under --prefix the buffer has no register of its own: several BRDFs
  // share the shader, and the engine binds each buffer.
  static std::string parameterBuffer(const Function &f, const std::vector<std::string> &names,
                                     const std::string &prefix) {
    if (f.params.empty())
      return "\n";
    std::string out = "\ncbuffer " + prefix + "BrdfParameters" + (prefix.empty() ? " : register(b0)" : "") + "\n{\n";
    for (size_t i = 0; i < f.params.size(); ++i) {
      const Parameter &p = f.params[i];
      std::string value = p.kind == ParamKind::Color ? "(" + formatShortest(p.defaultValue[0]) + ", " +
                                                           formatShortest(p.defaultValue[1]) + ", " +
                                                           formatShortest(p.defaultValue[2]) + ")"
                                                     : formatShortest(p.defaultValue[0]);
      std::string detail = describeParameter(p, names[i]);
      out += "  " + std::string(p.type() == Type::Vec3 ? "float3 " : "float ") + names[i] + ";  // default " + value +
             (detail.empty() ? "" : ", " + detail) + "\n";
    }
    return out + "};\n\n";
  }

  static std::string varyings(const ShaderInterface &s) {
    std::string out = "struct BrdfVaryings\n{\n  float4 position : SV_Position;\n";
    if (s.position)
      out += "  float3 worldPosition : TEXCOORD0;\n";
    if (s.normal)
      out += "  float3 normal : TEXCOORD1;\n";
    if (s.tangentFrame)
      out += "  float3 tangent : TEXCOORD2;\n  float3 bitangent : TEXCOORD3;\n";
    return out + "};\n";
  }

  static std::string vertexShader(const Function &f) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    bool normal = s.normal || s.tangentFrame;
    std::string out = generatedHeader(f, "vertex shader") + "// Interface: docs/targets/hlsl.md\n\n";
    out += "cbuffer BrdfTransforms : register(b2)\n{\n  float4x4 brdf_ModelMatrix;\n"
           "  float4x4 brdf_ViewProjectionMatrix;\n";
    if (normal)
      out += "  float3x3 brdf_NormalMatrix;\n";
    out += "};\n\nstruct BrdfVertex\n{\n  float3 position : POSITION;\n";
    if (normal)
      out += "  float3 normal : NORMAL;\n";
    if (s.tangentFrame)
      out += "  float4 tangent : TANGENT; // xyz: tangent, w: bitangent sign\n";
    out += "};\n\n" + varyings(s) + "\nBrdfVaryings main(BrdfVertex v)\n{\n  BrdfVaryings o;\n";
    out += "  float4 world = mul(brdf_ModelMatrix, float4(v.position, 1.0));\n";
    out += "  o.position = mul(brdf_ViewProjectionMatrix, world);\n";
    if (s.position)
      out += "  o.worldPosition = world.xyz;\n";
    if (normal)
      out += std::string("  ") + (s.normal ? "o.normal" : "float3 normal") +
             " = normalize(mul(brdf_NormalMatrix, v.normal));\n";
    if (s.tangentFrame) {
      out += "  o.tangent = normalize(mul((float3x3)brdf_ModelMatrix, v.tangent.xyz));\n";
      out += std::string("  o.bitangent = cross(") + (s.normal ? "o.normal" : "normal") + ", o.tangent) * v.tangent.w;\n";
    }
    return out + "  return o;\n}\n";
  }

  static std::string pixelShader(const Function &f, const std::string &parameters, const std::string &function,
                                 const std::string &entry, const std::string &parameterStruct) {
    ShaderInterface s = ShaderInterface::forFunction(f);
    std::string out = generatedHeader(f, "pixel shader") + "// Interface: docs/targets/hlsl.md\n" + parameters;
    out += "cbuffer BrdfLight : register(b1)\n{\n";
    out += "  float3 brdf_LightPosition;   // world space\n  float3 brdf_CameraPosition;  // world space\n";
    out += "  float3 brdf_LightIntensity;\n};\n\n" + varyings(s) + "\n" + function + "\n";
    out += "float4 main(BrdfVaryings input) : SV_Target\n{\n";
    ShaderBody body = shaderBody(f, {"float3", "input.worldPosition", "input.normal", "input.tangent", "input.bitangent"},
                                 entry, parameterStruct);
    return out + body.statements + "  return float4(" + body.radiance + ", 1.0);\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createHlslTarget() { return std::make_unique<HlslTarget>(); }

} // namespace brdf

// Unity backend: a Shader Graph Custom Function file (node Type "File"):
// `void NAME_float(in float3 I, ..., out float3 Out)` and its `NAME_half`
// twin, every parameter an `in` argument wired in the graph, no globals
// (Unity owns the material's constant buffer), an include guard. The BRDF
// itself is the HLSL function the HLSL target prints, with its parameters
// as arguments (NodeFunction). Interface: docs/targets/unity.md.
#include "HlslEmitter.h"
#include "NodeFunction.h"
#include "Reflection.h"
#include "TargetSupport.h"
#include "brdf/JsonText.h"
#include "brdf/Target.h"

namespace brdf {
namespace {

class UnityTarget final : public Target {
public:
  std::string_view name() const override { return "unity"; }
  const OperationTable &operations() const override { return hlslOperations(); }
  // The Custom Function node's file.
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".hlsl", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    Expected<NodeFunction> fn = emitNodeFunction(f, options, "Unity", {"Out", "half2", "half3", "half4"});
    if (!fn)
      return forward(fn);
    if (options.emit == EmitKind::Reflection) {
      nlohmann::ordered_json j = reflect(f, "unity", fn->entry, fn->parameterNames);
      j["custom_function"] = {{"type", "File"},
                              {"name", fn->entry},
                              {"inputs", fn->argumentsJson()},
                              {"outputs", nlohmann::ordered_json::array({{{"name", "Out"}, {"type", "float3"}}})}};
      return jsonText(j);
    }
    bool file = options.emit == EmitKind::Shader;
    std::string out = generatedHeader(f, file ? "a Unity Shader Graph Custom Function file (Type File, Name " +
                                                    fn->entry + ")"
                                              : "the Unity Custom Function's definitions, to include in a file") +
                      "// Interface: docs/targets/unity.md\n";
    std::string guard = includeGuardMacro(fn->entry, "UNITY_INCLUDED");
    if (file)
      out += "#ifndef " + guard + "\n#define " + guard + "\n";
    out += "\n" + fn->definitions + "\n" + wrapper(*fn, "float") + "\n" +
           "// Shader Graph calls this one in a half-precision graph. The BRDF is still\n"
           "// evaluated in float: half's 11-bit mantissa and 65504 maximum would not\n"
           "// keep a sharp highlight's value.\n" +
           wrapper(*fn, "half");
    if (file)
      out += "\n#endif // " + guard + "\n";
    return out;
  }

private:
  // void NAME_float(in float3 I, ..., out float3 Out): Shader Graph's
  // calling convention, the precision as the name's suffix.
  static std::string wrapper(const NodeFunction &fn, const std::string &precision) {
    std::string arguments;
    for (const CLikeEmitter::Argument &a : fn.arguments)
      arguments += "in " + precision + (a.type == Type::Vec3 ? "3 " : " ") + a.name + ", ";
    std::string value = precision == "float" ? fn.call() : "(half3)" + fn.call();
    return "void " + fn.entry + "_" + precision + "(" + arguments + "out " + precision + "3 Out) {\n  Out = " + value +
           ";\n}\n";
  }
};

} // namespace

std::unique_ptr<Target> createUnityTarget() { return std::make_unique<UnityTarget>(); }

} // namespace brdf

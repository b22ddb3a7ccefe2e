// Unreal backend: a material Custom node. --emit=function writes the
// `.ush` shader include with the BRDF function (every parameter an
// argument, no globals, an include guard); --emit=shader the node's Code,
// one `return` calling it with the node's inputs, named as the function's
// arguments; the reflection lists those inputs (name, type) in order.
// Interface: docs/targets/unreal.md.
#include "HlslEmitter.h"
#include "NodeFunction.h"
#include "Reflection.h"
#include "TargetSupport.h"
#include "brdf/JsonText.h"
#include "brdf/Target.h"

namespace brdf {
namespace {

class UnrealTarget final : public Target {
public:
  std::string_view name() const override { return "unreal"; }
  const OperationTable &operations() const override { return hlslOperations(); }
  // The .ush include the node's Include File Paths name, and the node's
  // Code, to paste (docs/targets/unreal.md).
  std::vector<TargetOutput> outputs(const std::string &profile) const override {
    return {targetOutput(".ush", EmitKind::Function, ShaderStage::Fragment, profile),
            targetOutput(".custom-node.hlsl", EmitKind::Shader, ShaderStage::Fragment, profile)};
  }

  Expected<std::string> generate(const Function &f, const TargetOptions &options) const override {
    // Unreal wraps the node's Code in a function of its own that takes
    // `Parameters` (FMaterialPixelParameters) before the inputs.
    Expected<NodeFunction> fn =
        emitNodeFunction(f, options, "Unreal", {"Parameters", "MaterialFloat", "MaterialFloat3"});
    if (!fn)
      return forward(fn);
    std::string code = "return " + fn->call() + ";\n";
    switch (options.emit) {
    case EmitKind::Reflection: {
      nlohmann::ordered_json j = reflect(f, "unreal", fn->entry, fn->parameterNames);
      j["custom_node"] = {{"code", code}, {"output_type", "CMOT Float3"}, {"inputs", fn->argumentsJson()}};
      return jsonText(j);
    }
    case EmitKind::Function: {
      std::string guard = includeGuardMacro(fn->entry, "USH");
      return generatedHeader(f, "an Unreal shader include (.ush) with the BRDF function, for a material Custom node") +
             "// Interface: docs/targets/unreal.md\n#ifndef " + guard + "\n#define " + guard + "\n\n" +
             fn->definitions + "\n#endif // " + guard + "\n";
    }
    case EmitKind::Material: // not written: Target::emit refuses these before generate()
    case EmitKind::Gradient:
    case EmitKind::Shader:
      break;
    }
    std::string inputs;
    for (const CLikeEmitter::Argument &a : fn->arguments)
      inputs += (inputs.empty() ? "" : ", ") + a.name;
    return generatedHeader(f, "the Code of an Unreal material Custom node (Output Type CMOT Float3)") +
           "// Interface: docs/targets/unreal.md\n"
           "// Include File Paths: the .ush file that --emit=function writes, which defines " +
           fn->entry + ".\n// Inputs, in this order: " + inputs + ".\n" + code;
  }
};

} // namespace

std::unique_ptr<Target> createUnrealTarget() { return std::make_unique<UnrealTarget>(); }

} // namespace brdf

#include "NodeFunction.h"
#include "HlslEmitter.h"
#include <cctype>

namespace brdf {
namespace {

// Two BRDFs in one material graph each bring their helpers (brdf_pow,
// brdf_fresnel) into the one shader the engine compiles: each overload is
// guarded so the second copy vanishes instead of redefining it.
class NodeFunctionEmitter final : public HlslEmitter {
protected:
  std::string helperDefinition(const std::string &name, Type t, const std::string &text) const override {
    std::string macro = includeGuardMacro(name, typeName(t) + "_DEFINED");
    std::string body = text.substr(0, text.size() - (text.size() > 1 && text.compare(text.size() - 2, 2, "\n\n") == 0));
    return "#ifndef " + macro + "\n#define " + macro + "\n" + body + "#endif\n\n";
  }
};

} // namespace

std::string includeGuardMacro(const std::string &entry, const std::string &suffix) {
  std::string out;
  for (char c : entry + "_" + suffix)
    out += std::isalnum((unsigned char)c) ? char(std::toupper((unsigned char)c)) : '_';
  return out;
}

std::string NodeFunction::call() const {
  std::string list;
  for (const CLikeEmitter::Argument &a : arguments)
    list += (list.empty() ? "" : ", ") + a.name;
  return entry + "(" + list + ")";
}

nlohmann::ordered_json NodeFunction::argumentsJson() const {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const CLikeEmitter::Argument &a : arguments)
    list.push_back({{"name", a.name}, {"type", a.type == Type::Float ? "float" : "float3"}});
  return list;
}

Expected<NodeFunction> emitNodeFunction(const Function &f, const TargetOptions &options,
                                        const std::string &targetName, const std::vector<std::string> &reserved) {
  if (!options.profile.empty())
    return failure("the " + targetName + " target has no profiles");
  if (options.stage == ShaderStage::Vertex)
    return failure("the " + targetName + " target has no vertex stage: the engine's own shader calls the function");
  if (options.parameters != ParameterPassing::Uniforms)
    return failure("the " + targetName + " target passes every parameter as an argument; --params=" +
                   (options.parameters == ParameterPassing::Struct ? "struct" : "ubo") + " does not apply");
  NodeFunctionEmitter emitter;
  emitter.configure(options);
  emitter.passParametersAsArguments();
  for (const std::string &name : reserved)
    emitter.reserveName(name);
  NodeFunction out;
  out.parameterNames = emitter.assignParamNames(f);
  out.entry = emitter.entryName(f);
  Expected<std::string> definitions = emitter.emitFunction(f, out.entry);
  if (!definitions)
    return forward(definitions);
  out.definitions = std::move(*definitions);
  out.arguments = emitter.functionArguments(f, out.parameterNames);
  return out;
}

} // namespace brdf

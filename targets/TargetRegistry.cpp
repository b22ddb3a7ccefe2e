#include "brdf/Target.h"
#include "brdf/TargetOutputs.h"
#include <cctype>

namespace brdf {

#define BRDF_TARGET(Name, Factory, Description) std::unique_ptr<Target> Factory();
#include "Targets.def"

const std::vector<TargetInfo> &registeredTargets() {
  static const std::vector<TargetInfo> targets = {
#define BRDF_TARGET(Name, Factory, Description) {Name, Description, &Factory},
#include "Targets.def"
  };
  return targets;
}

std::unique_ptr<Target> createTarget(std::string_view name) {
  for (const TargetInfo &info : registeredTargets())
    if (info.name == name)
      return info.create();
  return nullptr;
}

TargetOutput targetOutput(std::string suffix, EmitKind emit, ShaderStage stage, const std::string &profile) {
  TargetOutput o{std::move(suffix), {}};
  o.options.emit = emit;
  o.options.stage = stage;
  o.options.profile = profile;
  return o;
}

std::vector<TargetOutput> targetOutputs(std::string_view target, const std::string &profile) {
  std::unique_ptr<Target> t = createTarget(target);
  return t ? t->outputs(profile) : std::vector<TargetOutput>{};
}

std::optional<ParameterPassing> parameterPassingNamed(std::string_view name) {
  if (name == "uniforms")
    return ParameterPassing::Uniforms;
  if (name == "struct")
    return ParameterPassing::Struct;
  if (name == "ubo")
    return ParameterPassing::UniformBlock;
  return std::nullopt;
}

Status targetOptionsNamed(std::string_view emit, std::string_view stage, std::string_view profile,
                               std::string_view prefix, std::string_view parameters, TargetOptions &options) {
  auto quoted = [](std::string_view s) { return "'" + std::string(s) + "'"; };
  if (stage == "vertex")
    options.stage = ShaderStage::Vertex;
  else if (stage == "fragment")
    options.stage = ShaderStage::Fragment;
  else
    return failure("unknown stage " + quoted(stage) + "; use fragment or vertex");
  bool known = false;
  for (EmitKind kind :
       {EmitKind::Shader, EmitKind::Function, EmitKind::Reflection, EmitKind::Material, EmitKind::Gradient})
    if (emit == emitKindName(kind)) {
      options.emit = kind;
      known = true;
    }
  if (!known)
    return failure("unknown --emit kind " + quoted(emit) + "; use shader, function, reflection, material or gradient");
  bool identifier = prefix.empty() || !std::isdigit((unsigned char)prefix[0]);
  for (char c : prefix)
    identifier &= std::isalnum((unsigned char)c) || c == '_';
  if (!identifier)
    return failure("--prefix " + quoted(prefix) +
                   " cannot start an identifier: use letters, digits and '_', not starting with a digit (such as "
                   "--prefix=ggx_)");
  // What some target reserves at the start of a name (GLSL: gl_, and __
  // anywhere; WGSL: __; C and C++: _ and a capital), and a length that
  // leaves room for the name it starts (the C-like targets shorten
  // identifiers past 64 characters, glslang stops at 1024): refused, so no
  // target is handed a prefix its front end rejects (issue #34, G12).
  std::string lower;
  for (char c : prefix)
    lower += char(std::tolower((unsigned char)c));
  const char *why = nullptr;
  if (lower.rfind("gl_", 0) == 0)
    why = "GLSL reserves names that start with gl_";
  else if (prefix.find("__") != std::string_view::npos)
    why = "GLSL reserves names with '__' and WGSL names that start with it";
  else if (prefix.size() >= 2 && prefix[0] == '_' && std::isupper((unsigned char)prefix[1]))
    why = "C and C++ reserve names that start with '_' and a capital";
  else if (prefix.size() > 32)
    why = "a prefix is at most 32 characters";
  if (why)
    return failure("--prefix " + quoted(prefix.size() > 40 ? prefix.substr(0, 40) : prefix) +
                   (prefix.size() > 40 ? "..." : "") + " cannot be used: " + why);
  if (auto passing = parameterPassingNamed(parameters))
    options.parameters = *passing;
  else
    return failure("unknown --params " + quoted(parameters) + "; use uniforms, struct or ubo");
  options.profile = profile;
  options.prefix = prefix;
  return {};
}

std::string knownTargetList() {
  std::string list;
  for (const TargetInfo &info : registeredTargets())
    list += (list.empty() ? "" : ", ") + std::string(info.name);
  return list;
}

} // namespace brdf

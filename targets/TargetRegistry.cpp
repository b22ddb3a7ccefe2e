#include "brdf/Target.h"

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

std::optional<ParameterPassing> parameterPassingNamed(std::string_view name) {
  if (name == "uniforms")
    return ParameterPassing::Uniforms;
  if (name == "struct")
    return ParameterPassing::Struct;
  if (name == "ubo")
    return ParameterPassing::UniformBlock;
  return std::nullopt;
}

std::string knownTargetList() {
  std::string list;
  for (const TargetInfo &info : registeredTargets())
    list += (list.empty() ? "" : ", ") + std::string(info.name);
  return list;
}

} // namespace brdf

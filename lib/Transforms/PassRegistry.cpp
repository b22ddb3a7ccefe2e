#include "brdf/Pass.h"

namespace brdf {

const std::vector<PassInfo> &registeredPasses() {
  static const std::vector<PassInfo> passes = {
#define BRDF_PASS(Name, Class, Description) {Name, Description, &create##Class},
#include "brdf/Passes.def"
  };
  return passes;
}

std::unique_ptr<Pass> createPass(std::string_view name, const PassOptions &options) {
  for (const PassInfo &info : registeredPasses())
    if (info.name == name)
      return info.create(options);
  return nullptr;
}

} // namespace brdf

// A transformation of one BRDF function, and the registry of named passes.
#pragma once
#include "brdf/Function.h"
#include <memory>
#include <string_view>
#include <vector>

namespace brdf {

class Pass {
public:
  virtual ~Pass() = default;
  virtual std::string_view name() const = 0;
  // Rewrites `f`; returns whether anything changed. The value the
  // interpreter computes must not change (up to floating rounding).
  virtual bool run(Function &f) = 0;
};

struct PassInfo {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<Pass> (*create)();
};

// Every pass, in the order of Passes.def.
const std::vector<PassInfo> &registeredPasses();
std::unique_ptr<Pass> createPass(std::string_view name);

// One factory per pass, defined in the pass's own file.
#define BRDF_PASS(Name, Class, Description) std::unique_ptr<Pass> create##Class();
#include "brdf/Passes.def"

} // namespace brdf

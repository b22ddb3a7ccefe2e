// dce: drops instructions whose values never reach the result (a variable
// bound and never used, operands orphaned by other passes). Builtins live
// as `input` instructions, so unused ones go with them; parameters stay,
// because they are the interface (prune-interface drops them on request).
#include "brdf/Pass.h"

namespace brdf {
namespace {
class DeadCodeElimination final : public Pass {
public:
  std::string_view name() const override { return "dce"; }
  bool run(Function &f) override {
    size_t before = f.body.size();
    f.removeDeadInstructions();
    return f.body.size() != before;
  }
};
} // namespace

std::unique_ptr<Pass> createDeadCodeElimination(const PassOptions &) { return std::make_unique<DeadCodeElimination>(); }

} // namespace brdf

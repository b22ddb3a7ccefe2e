// dce: drops instructions whose values never reach the result (a variable
// bound and never used, operands orphaned by other passes), and then the
// parameters nothing reads any more, so a renderer need not set them.
// Builtins live as `input` instructions, so unused ones go with them.
#include "brdf/Pass.h"

namespace brdf {
namespace {
class DeadCodeElimination final : public Pass {
public:
  std::string_view name() const override { return "dce"; }
  bool run(Function &f) override {
    size_t before = f.body.size();
    f.removeDeadInstructions();
    std::vector<bool> used(f.params.size(), false);
    for (const auto &inst : f.body)
      if (inst->op == Opcode::Param)
        used[inst->index] = true;
    std::vector<unsigned> newIndex(f.params.size());
    std::vector<Parameter> kept;
    for (size_t i = 0; i < f.params.size(); ++i)
      if (used[i]) {
        newIndex[i] = unsigned(kept.size());
        kept.push_back(std::move(f.params[i]));
      }
    bool removedParams = kept.size() != f.params.size();
    f.params = std::move(kept);
    for (auto &inst : f.body)
      if (inst->op == Opcode::Param)
        inst->index = newIndex[inst->index];
    return removedParams || f.body.size() != before;
  }
};
} // namespace

std::unique_ptr<Pass> createDeadCodeElimination(const PassOptions &) { return std::make_unique<DeadCodeElimination>(); }

} // namespace brdf

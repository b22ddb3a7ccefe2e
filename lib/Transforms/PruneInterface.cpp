// prune-interface: drops the parameters the program no longer reads, and
// the tangent frame when nothing reads it, so an engine sets fewer
// uniforms. It is the one pass that changes the interface (signature,
// parameters, reflection), so no -O level runs it: it runs only when asked
// (-passes=prune-interface, or --prune-interface after the pipeline).
#include "brdf/FrameDependence.h"
#include "brdf/Pass.h"

namespace brdf {
namespace {
class PruneInterface final : public Pass {
public:
  std::string_view name() const override { return "prune-interface"; }
  bool run(Function &f) override {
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
    bool changed = kept.size() != f.params.size();
    f.params = std::move(kept);
    for (auto &inst : f.body)
      if (inst->op == Opcode::Param)
        inst->index = newIndex[inst->index];
    if (f.tangentFrame && !needsTangentFrame(f)) {
      f.tangentFrame = false;
      changed = true;
    }
    return changed;
  }
};
} // namespace

std::unique_ptr<Pass> createPruneInterface(const PassOptions &) { return std::make_unique<PruneInterface>(); }

} // namespace brdf

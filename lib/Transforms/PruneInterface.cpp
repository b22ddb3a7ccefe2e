// prune-interface: drops the parameters the program no longer reads, and
// the tangent frame when nothing reads it, so an engine sets fewer
// uniforms. It is the one pass that changes the interface (signature,
// parameters, reflection), so no -O level runs it: it runs only when asked
// (-passes=prune-interface, or --prune-interface after the pipeline).
#include "brdf/FrameDependence.h"
#include "brdf/Pass.h"
#include <algorithm>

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
    bool changed = std::find(used.begin(), used.end(), false) != used.end();
    f.removeParameters(used);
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

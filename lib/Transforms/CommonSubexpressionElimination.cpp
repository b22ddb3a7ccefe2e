// cse: value numbering over the DAG. Two instructions with the same opcode,
// type, immediate and operands are one value; commutative operations match
// with their operands in either order, so dot(N, H) and dot(H, N) merge.
#include "brdf/Pass.h"
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>

namespace brdf {
namespace {

struct ValueKey {
  Opcode op;
  Type type;
  unsigned index;
  std::array<uint64_t, 3> constantBits;
  std::array<const Instruction *, 3> operands;
  bool operator<(const ValueKey &o) const {
    return std::tie(op, type, index, constantBits, operands) <
           std::tie(o.op, o.type, o.index, o.constantBits, o.operands);
  }
};

class CommonSubexpressionElimination final : public Pass {
public:
  std::string_view name() const override { return "cse"; }
  bool run(Function &f) override {
    std::unordered_map<Instruction *, Instruction *> replacement;
    std::map<ValueKey, Instruction *> seen;
    bool changed = false;
    for (auto &inst : f.body) {
      for (unsigned k = 0; k < inst->numOperands; ++k)
        if (auto it = replacement.find(inst->operands[k]); it != replacement.end())
          inst->operands[k] = it->second;
      ValueKey key{inst->op, inst->type, inst->index, {}, {}};
      if (inst->op == Opcode::Const) // bits, so 0 and -0 stay apart and NaN matches NaN
        for (int k = 0; k < 3; ++k)
          std::memcpy(&key.constantBits[k], &inst->constant[k], sizeof(double));
      for (unsigned k = 0; k < inst->numOperands; ++k)
        key.operands[k] = inst->operands[k];
      if (isCommutative(inst->op) && std::less<>()(key.operands[1], key.operands[0]))
        std::swap(key.operands[0], key.operands[1]);
      auto [it, inserted] = seen.try_emplace(key, inst.get());
      if (!inserted) {
        replacement[inst.get()] = it->second;
        if (it->second->name.empty())
          it->second->name = inst->name;
        changed = true;
      }
    }
    if (auto it = replacement.find(f.result); it != replacement.end())
      f.result = it->second;
    if (changed)
      f.removeDeadInstructions();
    return changed;
  }
};
} // namespace

std::unique_ptr<Pass> createCommonSubexpressionElimination(const PassOptions &) {
  return std::make_unique<CommonSubexpressionElimination>();
}

} // namespace brdf

// constfold: evaluates every instruction whose operands are all constants,
// through the interpreter's own evaluateInstruction so that folding and
// interpretation cannot disagree, and resolves selects whose condition is
// a constant.
#include "brdf/Interpreter.h"
#include "brdf/Pass.h"
#include "brdf/Rewriter.h"

namespace brdf {
namespace {
class ConstantFolding final : public Pass {
public:
  std::string_view name() const override { return "constfold"; }
  bool run(Function &f) override {
    Rewriter rewriter(f);
    return rewriter.run([&](Instruction &inst) -> Instruction * {
      if (opcodeKind(inst.op) == OpcodeKind::Leaf)
        return nullptr;
      if (inst.op == Opcode::Select && inst.operands[0]->op == Opcode::Const)
        return inst.operands[0]->constant[0] != 0 ? inst.operands[1] : inst.operands[2];
      Vec3d values[3];
      for (unsigned k = 0; k < inst.numOperands; ++k) {
        if (inst.operands[k]->op != Opcode::Const)
          return nullptr;
        values[k] = inst.operands[k]->constant;
      }
      // A constant carries nothing but its value (a float's in every lane):
      // the component or degree the instruction had would make CSE tell
      // equal constants apart.
      Vec3d v = evaluateInstruction<double>(inst, values);
      return inst.type == Type::Float ? rewriter.constFloat(v[0]) : rewriter.constVec3(v[0], v[1], v[2]);
    });
  }
};
} // namespace

std::unique_ptr<Pass> createConstantFolding(const PassOptions &) { return std::make_unique<ConstantFolding>(); }

} // namespace brdf

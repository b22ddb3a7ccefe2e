// The IR expansions of the composite operations (Lowering Expand in
// Opcodes.def), one function per opcode, named expand<Enum>: a row marked
// Expand without its function here does not compile. Each is written with
// the Rewriter, so it lands before the instruction it replaces, with its
// source location, and later uses are remapped.
#include "brdf/Expansions.h"
#include "brdf/InstructionMap.h"
#include "brdf/Rewriter.h"
#include <algorithm>

namespace brdf {

namespace {

Instruction *constantLike(Rewriter &r, double v, Type t) {
  return t == Type::Float ? r.constFloat(v) : r.constVec3(v, v, v);
}

// The real cube root, odd as the language's cbrt is (cbrt(-8) = -2):
// sign(x) |x|^(1/3). GLSL, HLSL and WGSL have no cube root, and their pow
// is undefined at a negative base, which |x| never is.
Instruction *expandCbrt(Rewriter &r, Instruction &inst) {
  Type t = inst.type;
  Instruction *x = inst.operands[0];
  Instruction *magnitude = r.create(Opcode::Abs, t, {x});
  Instruction *root = r.create(Opcode::Pow, t, {magnitude, constantLike(r, 1.0 / 3.0, t)});
  Instruction *sign = r.create(Opcode::Sign, t, {x});
  return r.create(Opcode::Mul, t, {sign, root});
}

// The expansion of one instruction, or null for an opcode without one.
Instruction *expansionOf(Rewriter &r, Instruction &inst) {
  switch (inst.op) {
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, ...) \
  BRDF_LOWERING_##Lowering(Enum)
#define BRDF_LOWERING_Expand(Enum) case Opcode::Enum: return expand##Enum(r, inst);
#define BRDF_LOWERING_Native(Enum)
#include "brdf/Opcodes.def"
#undef BRDF_LOWERING_Expand
#undef BRDF_LOWERING_Native
#define BRDF_OPCODE(Enum, Spelling, NumOperands, Kind, Property, Rounding, Range, Frame, Guard, Lowering, ...) \
  BRDF_LOWERING_##Lowering(Enum)
#define BRDF_LOWERING_Expand(Enum)
#define BRDF_LOWERING_Native(Enum) case Opcode::Enum:
#include "brdf/Opcodes.def"
#undef BRDF_LOWERING_Expand
#undef BRDF_LOWERING_Native
    return nullptr;
  }
  return nullptr;
}

} // namespace

Function cloneFunction(const Function &f) {
  Function copy;
  copy.name = f.name;
  copy.sourceFile = f.sourceFile;
  copy.cosineIncluded = f.cosineIncluded;
  copy.tangentFrame = f.tangentFrame;
  copy.params = f.params;
  copy.resultLoc = f.resultLoc;
  InstructionMap<Instruction *> mapped(f, nullptr);
  for (const Instruction *inst : f.body) {
    Instruction *c = copy.create(inst->op, inst->type, {}, inst->loc);
    c->numOperands = inst->numOperands;
    for (unsigned k = 0; k < inst->numOperands; ++k)
      c->operands[k] = mapped.at(inst->operands[k]);
    c->index = inst->index;
    c->constant = inst->constant;
    c->name = inst->name;
    mapped[inst] = copy.append(c);
  }
  copy.result = f.result ? mapped.at(f.result) : nullptr;
  return copy;
}

bool needsExpansion(const Function &f, const std::function<bool(Opcode)> &expand) {
  return std::any_of(f.body.begin(), f.body.end(), [&](const Instruction *inst) {
    return opcodeLowering(inst->op) == OpcodeLowering::Expand && expand(inst->op);
  });
}

bool expandOperations(Function &f, const std::function<bool(Opcode)> &expand) {
  Rewriter r(f);
  return r.run([&](Instruction &inst) -> Instruction * {
    return expand(inst.op) ? expansionOf(r, inst) : nullptr;
  });
}

} // namespace brdf

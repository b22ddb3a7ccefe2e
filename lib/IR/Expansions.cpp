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

// @hemisphere's mask: the value where both cosines are positive, else 0,
// as a select (every target has one).
Instruction *expandHemisphere(Rewriter &r, Instruction &inst) {
  Instruction *zero = r.constFloat(0);
  Instruction *lit = r.create(Opcode::Gt, Type::Float, {inst.operands[1], zero});
  Instruction *seen = r.create(Opcode::Gt, Type::Float, {inst.operands[2], zero});
  return r.select(r.create(Opcode::And, Type::Float, {lit, seen}), inst.operands[0], zero);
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

Instruction *schlickFresnel(IRBuilder &b, Instruction *f0, Instruction *c, Type t, const LocalNames &names) {
  // One statement per instruction: argument evaluation order is
  // unspecified in C++, and the IR must not depend on the compiler.
  Instruction *m = b.create(Opcode::Sub, Type::Float, {b.constFloat(1), c});
  Instruction *m2 = b.create(Opcode::Mul, Type::Float, {m, m});
  m->name = names.first;
  m2->name = names.second;
  Instruction *m4 = b.create(Opcode::Mul, Type::Float, {m2, m2});
  Instruction *weight = b.create(Opcode::Mul, Type::Float, {m4, m});
  Instruction *one = t == Type::Float ? b.constFloat(1) : b.constVec3(1, 1, 1);
  Instruction *oneMinus = b.create(Opcode::Sub, t, {one, f0});
  Instruction *scaled = b.create(Opcode::Mul, t, {oneMinus, b.broadcast(weight, t)});
  return b.create(Opcode::Add, t, {f0, scaled});
}

Instruction *signCorrectPow(IRBuilder &b, Instruction *x, Instruction *y, const LocalNames &names) {
  Type t = Type::Float;
  Instruction *zero = b.constFloat(0);
  Instruction *p = b.create(Opcode::Pow, t, {b.create(Opcode::Abs, t, {x}), y});
  Instruction *m = b.create(Opcode::Select, t, {b.create(Opcode::Eq, t, {y, zero}), b.constFloat(1), p});
  Instruction *n = b.create(Opcode::Neg, t, {m});
  Instruction *half = b.create(Opcode::Mul, t, {y, b.constFloat(0.5)});
  Instruction *odd = b.create(Opcode::Ne, t, {b.create(Opcode::Fract, t, {half}), zero});
  Instruction *s = b.create(Opcode::Select, t, {odd, n, m});
  p->name = names.first;
  m->name = names.second;
  n->name = names.third;
  s->name = names.fourth;
  return b.create(Opcode::Select, t, {b.create(Opcode::Lt, t, {x, zero}), s, m});
}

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
  for (const Partial &d : f.partials)
    copy.partials.push_back({d.param, d.component, mapped.at(d.value)});
  return copy;
}

Function withoutPartials(const Function &f) {
  Function value = cloneFunction(f);
  value.partials.clear();
  value.removeDeadInstructions();
  return value;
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

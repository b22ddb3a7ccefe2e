#include "brdf/ValueCloner.h"
#include <algorithm>

namespace brdf {

Instruction *ValueCloner::clone(const Instruction *root) {
  std::fill(copies_.begin(), copies_.end(), nullptr);
  std::vector<char> needed(from_.instructionLimit(), 0);
  std::vector<const Instruction *> stack{root};
  while (!stack.empty()) {
    const Instruction *x = stack.back();
    stack.pop_back();
    if (needed[x->id])
      continue;
    needed[x->id] = 1;
    if (replaces && replaces(x))
      continue;
    for (unsigned k = 0; k < x->numOperands; ++k)
      stack.push_back(x->operand(k));
  }
  for (const Instruction *x : from_.body)
    if (needed[x->id])
      copies_[x->id] = copy(x);
  return copies_[root->id];
}

Instruction *ValueCloner::copy(const Instruction *x) {
  IRBuilder &b = into_;
  b.setLocation(x->loc);
  if (replaces && replaces(x))
    return replacement(x, b);
  switch (x->op) {
  case Opcode::Const:
    return x->type == Type::Float ? b.constFloat(x->constant[0])
                                  : b.constVec3(x->constant[0], x->constant[1], x->constant[2]);
  case Opcode::Param: return b.param(x->index);
  case Opcode::Input: return b.input(x->builtin());
  default: break;
  }
  const Opcode op = opcodeOf ? opcodeOf(x) : x->op;
  const unsigned immediate = hasIndexImmediate(op) ? x->index : 0;
  Instruction *ops[3] = {};
  for (unsigned k = 0; k < x->numOperands; ++k)
    ops[k] = copies_[x->operand(k)->id];
  switch (x->numOperands) {
  case 1: return b.create(op, x->type, {ops[0]}, immediate);
  case 2: return b.create(op, x->type, {ops[0], ops[1]}, immediate);
  default: return b.create(op, x->type, {ops[0], ops[1], ops[2]}, immediate);
  }
}

} // namespace brdf

// Copies what one value of a function is computed from into another
// function with the same parameter list, through an IRBuilder: the
// sampler's plan cuts its per-lobe functions out of a formula this way, and
// energy compensation its lobe. Hooks replace chosen instructions (their
// operands are then not copied for them) and change an operation.
#pragma once
#include "brdf/IRBuilder.h"
#include <functional>
#include <vector>

namespace brdf {

class ValueCloner {
public:
  ValueCloner(const Function &from, IRBuilder &into) : from_(from), into_(into), copies_(from.instructionLimit()) {}

  // Whether `replacement` stands in for x (asked before x's operands are visited).
  std::function<bool(const Instruction *)> replaces;
  std::function<Instruction *(const Instruction *, IRBuilder &)> replacement;
  // The operation x's copy gets (default: x's own); same operands and type.
  std::function<Opcode(const Instruction *)> opcodeOf;

  // `root`'s copy, and of everything it needs, appended in body order.
  Instruction *clone(const Instruction *root);
  IRBuilder &builder() { return into_; }

private:
  Instruction *copy(const Instruction *x);
  const Function &from_;
  IRBuilder &into_;
  std::vector<Instruction *> copies_;
};

} // namespace brdf

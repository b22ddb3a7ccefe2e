// Rebuilds a function's instruction list in one forward walk, so a pass can
// replace an instruction by another value or insert new instructions just
// before it, with every later use remapped. A Rewriter is the IRBuilder of
// a pass: what it creates during a visit lands before the visited
// instruction, with its source location, and counts as a change.
#pragma once
#include "brdf/IRBuilder.h"
#include <functional>

namespace brdf {

class Rewriter : public IRBuilder {
public:
  explicit Rewriter(Function &f) : IRBuilder(f, &body_) {}

  // Calls `visit` on each instruction in order, its operands already
  // remapped. `visit` returns null to keep the instruction, or the value
  // that replaces it (an earlier instruction, or one it created with the
  // builder's methods). Returns whether anything changed: a replacement,
  // an instruction created, or an operand set. Dead instructions are
  // removed at the end.
  bool run(const std::function<Instruction *(Instruction &)> &visit);

  // Makes operand k of the visited instruction `inst` read `value` (an
  // earlier value, or one created during this visit), recording the change.
  void setOperand(Instruction &inst, unsigned k, Instruction *value);

private:
  std::vector<Instruction *> body_;
  bool changed_ = false;
};

} // namespace brdf

// Rebuilds a function's instruction list in one forward walk, so a pass can
// replace an instruction by another value or insert new instructions just
// before it, with every later use remapped.
#pragma once
#include "brdf/Function.h"
#include <functional>
#include <initializer_list>

namespace brdf {

class Rewriter {
public:
  explicit Rewriter(Function &f) : f_(f) {}

  // Calls `visit` on each instruction in order, its operands already
  // remapped. `visit` returns null to keep the instruction, or the value
  // that replaces it (an earlier instruction, or one it created with the
  // methods below). Returns whether anything changed; dead instructions are
  // removed at the end.
  bool run(const std::function<Instruction *(Instruction &)> &visit);

  // Instructions created during `visit`, placed before the visited one and
  // given its source location.
  Instruction *constFloat(double value);
  Instruction *constVec3(double x, double y, double z);
  Instruction *create(Opcode op, Type type, std::initializer_list<Instruction *> operands);
  // A float splatted when `like` is a vec3; `x` itself otherwise.
  Instruction *broadcast(Instruction *x, Type like);

  // Marks the function changed when a visit edits an instruction in place.
  void markChanged() { changed_ = true; }

private:
  Function &f_;
  std::vector<Instruction *> body_;
  SourceLocation loc_;
  bool changed_ = false;
};

} // namespace brdf

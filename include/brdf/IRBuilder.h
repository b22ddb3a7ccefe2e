// The one way to create IR: typed instructions, each with its immediate
// (extract's component, an approximation's degree) given when it is made,
// placed at an insertion point: the end of the function (the frontend, the
// IR parser), or just before the instruction a Rewriter visits (every
// pass: brdf/Rewriter.h is an IRBuilder). elementwise() and select() insert
// the float-to-vec3 splats that the language's broadcasting implies, so
// every elementwise instruction sees operands of one type.
#pragma once
#include "brdf/Function.h"
#include <initializer_list>
#include <map>
#include <vector>

namespace brdf {

class IRBuilder {
public:
  // Appends at the end of `function`'s body.
  explicit IRBuilder(Function &function) : f_(function), into_(&function.body) {}

  // Location given to every instruction created from now on.
  void setLocation(SourceLocation loc) { loc_ = loc; }
  SourceLocation location() const { return loc_; }

  Instruction *constFloat(double value);
  Instruction *constVec3(double x, double y, double z);
  // One instruction per parameter and per builtin, created on first use.
  Instruction *param(unsigned index);
  Instruction *input(Builtin b);

  Instruction *splat(Instruction *scalar);
  // A float splatted when `like` is a vec3; `x` itself otherwise.
  Instruction *broadcast(Instruction *x, Type like);
  Instruction *extract(Instruction *vector, unsigned component);
  // Elementwise and logic operations with broadcasting: a float beside a
  // vec3 is splatted and the result is a vec3 (logic results stay float).
  Instruction *elementwise(Opcode op, std::initializer_list<Instruction *> operands);
  Instruction *select(Instruction *cond, Instruction *a, Instruction *b);
  // Any opcode with an explicit result type and no conversions, and its
  // immediate where the opcode has one (Property Immediate in Opcodes.def).
  Instruction *create(Opcode op, Type type, std::initializer_list<Instruction *> operands, unsigned immediate = 0);

protected:
  // Inserts into `into` instead, a list the caller places in the body.
  IRBuilder(Function &function, std::vector<Instruction *> *into) : f_(function), into_(into) {}
  Function &f_;

private:
  std::vector<Instruction *> *into_;
  SourceLocation loc_;
  std::map<unsigned, Instruction *> params_;
  std::map<Builtin, Instruction *> inputs_;
};

} // namespace brdf

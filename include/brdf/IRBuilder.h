// Creates typed instructions at the end of a function, inserting the
// float-to-vec3 splats that the language's broadcasting implies, so every
// elementwise instruction sees operands of one type.
#pragma once
#include "brdf/Function.h"
#include <initializer_list>
#include <map>

namespace brdf {

class IRBuilder {
public:
  explicit IRBuilder(Function &function) : f_(function) {}

  // Location given to every instruction created from now on.
  void setLocation(SourceLocation loc) { loc_ = loc; }
  SourceLocation location() const { return loc_; }

  Instruction *constFloat(double value);
  Instruction *constVec3(double x, double y, double z);
  // One instruction per parameter and per builtin, created on first use.
  Instruction *param(unsigned index);
  Instruction *input(Builtin b);

  Instruction *splat(Instruction *scalar);
  Instruction *extract(Instruction *vector, unsigned component);
  // Elementwise and logic operations with broadcasting: a float beside a
  // vec3 is splatted and the result is a vec3 (logic results stay float).
  Instruction *elementwise(Opcode op, std::initializer_list<Instruction *> operands);
  Instruction *select(Instruction *cond, Instruction *a, Instruction *b);
  // Any opcode with an explicit result type and no conversions.
  Instruction *create(Opcode op, Type type, std::initializer_list<Instruction *> operands);

private:
  Function &f_;
  SourceLocation loc_;
  std::map<unsigned, Instruction *> params_;
  std::map<Builtin, Instruction *> inputs_;
};

} // namespace brdf
